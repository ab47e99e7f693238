#include "run_list.hpp"

#include <algorithm>
#include <fstream>
#include <functional>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "lookahead/support/input_file.hpp"
#include "lookahead/support/output_file.hpp"

namespace lookahead::suite {

namespace fs = std::filesystem;

namespace {

nlohmann::json problem_json(const Problem& p) {
  return {{"domain", p.domain},
          {"domain_file", p.domain_file.string()},
          {"problem_file", p.problem_file.string()},
          {"name", p.name},
          {"size", p.size ? nlohmann::json(*p.size) : nlohmann::json(nullptr)},
          {"objects", p.objects},
          {"order", p.order}};
}

Problem problem_from(const nlohmann::json& j) {
  Problem p;
  p.domain = j.at("domain").get<std::string>();
  p.domain_file = j.at("domain_file").get<std::string>();
  p.problem_file = j.at("problem_file").get<std::string>();
  p.name = j.at("name").get<std::string>();
  if (!j.at("size").is_null()) p.size = j.at("size").get<long>();
  p.objects = j.at("objects").get<int>();
  p.order = j.at("order").get<std::size_t>();
  return p;
}

nlohmann::json config_json(const Config& c) {
  return {{"name", c.name},
          {"kind", c.kind == Config::Kind::planner ? "planner" : "external"},
          {"planner_args", c.planner_args},
          {"command_template", c.command_template},
          {"description", c.description}};
}

Config config_from(const nlohmann::json& j) {
  Config c;
  c.name = j.at("name").get<std::string>();
  c.kind = j.at("kind").get<std::string>() == "planner" ? Config::Kind::planner
                                                        : Config::Kind::external;
  c.planner_args = j.at("planner_args").get<std::vector<std::string>>();
  c.command_template = j.at("command_template").get<std::string>();
  c.description = j.at("description").get<std::string>();
  return c;
}

nlohmann::json list_json(const RunList& list) {
  const RunOptions& o = list.options;
  nlohmann::json problems = nlohmann::json::array();
  for (const auto& p : o.problems) problems.push_back(problem_json(p));
  nlohmann::json configs = nlohmann::json::array();
  for (const auto& c : o.configs) configs.push_back(config_json(c));
  return {{"submission", list.submission},
          {"out_dir", o.out_dir.string()},
          {"time_limit_s", o.time_limit_s},
          {"memory_limit_mb", o.memory_limit_mb},
          {"planner", o.planner.string()},
          {"validator", o.validator.string()},
          {"limit_address_space", o.limit_address_space},
          {"validate_time_limit_s", o.validate_time_limit_s},
          {"runs_per_task", list.runs_per_task},
          {"problems", problems},
          {"configs", configs},
          {"runs", list.runs}};
}

RunList list_from(const nlohmann::json& j) {
  RunList list;
  list.submission = j.at("submission").get<int>();
  RunOptions& o = list.options;
  o.out_dir = j.at("out_dir").get<std::string>();
  o.time_limit_s = j.at("time_limit_s").get<double>();
  o.memory_limit_mb = j.at("memory_limit_mb").get<std::uint64_t>();
  o.planner = j.at("planner").get<std::string>();
  o.validator = j.at("validator").get<std::string>();
  o.limit_address_space = j.at("limit_address_space").get<bool>();
  o.validate_time_limit_s = j.at("validate_time_limit_s").get<double>();
  o.jobs = 1;
  o.progress = false;
  for (const auto& p : j.at("problems")) o.problems.push_back(problem_from(p));
  for (const auto& c : j.at("configs")) o.configs.push_back(config_from(c));
  list.runs = j.at("runs").get<std::vector<std::pair<std::size_t, std::size_t>>>();
  list.runs_per_task = std::max<std::size_t>(1, j.at("runs_per_task").get<std::size_t>());
  for (const auto& [p, c] : list.runs) {
    if (p >= o.problems.size() || c >= o.configs.size()) {
      throw std::invalid_argument("run index out of range");
    }
  }
  return list;
}

}  // namespace

std::pair<std::size_t, std::size_t> slice_bounds(std::size_t run_count, std::size_t runs_per_task,
                                                 std::size_t task_index) {
  const std::size_t k = std::max<std::size_t>(1, runs_per_task);
  const std::size_t begin = std::min(run_count, task_index * k);
  return {begin, std::min(run_count, begin + k)};
}

std::size_t RunList::task_count() const {
  const std::size_t k = std::max<std::size_t>(1, runs_per_task);
  return (runs.size() + k - 1) / k;
}

std::vector<RunRef> RunList::slice(std::size_t task_index) const {
  auto [begin, end] = slice_bounds(runs.size(), runs_per_task, task_index);
  std::vector<RunRef> out;
  for (std::size_t i = begin; i < end; ++i) {
    out.push_back({&options.problems[runs[i].first], &options.configs[runs[i].second]});
  }
  return out;
}

RunList make_run_list(int submission, const RunOptions& options, const std::vector<RunRef>& runs,
                      std::size_t runs_per_task) {
  RunList list;
  list.submission = submission;
  list.options = options;
  list.runs_per_task = std::max<std::size_t>(1, runs_per_task);
  // Position of `item` in `items` (std::less: defined for pointers into different arrays).
  auto position = [](const auto* item, const auto& items) {
    const auto* begin = items.data();
    const auto* end = begin + items.size();
    std::less<const void*> less;
    if (less(item, begin) || !less(item, end)) {
      throw std::invalid_argument("make_run_list: a run that is not one of the options' pairs");
    }
    return static_cast<std::size_t>(item - begin);
  };
  for (const auto& run : runs) {
    list.runs.emplace_back(position(run.problem, options.problems),
                           position(run.config, options.configs));
  }
  return list;
}

fs::path slurm_dir(const fs::path& out_dir) { return out_dir / "slurm"; }

fs::path run_list_path(const fs::path& out_dir, int submission) {
  return slurm_dir(out_dir) / ("submission-" + std::to_string(submission) + ".json");
}

fs::path task_dir(const fs::path& out_dir, int submission, std::size_t task_index) {
  return slurm_dir(out_dir) / "tasks" /
         (std::to_string(submission) + "-" + std::to_string(task_index));
}

void write_run_list(const RunList& list) {
  std::error_code ec;
  fs::create_directories(slurm_dir(list.options.out_dir), ec);
  if (ec) throw SuiteIoError("cannot create " + slurm_dir(list.options.out_dir).string());
  try {
    support::write_output_file(run_list_path(list.options.out_dir, list.submission).string(),
                               list_json(list).dump() + "\n");
  } catch (const support::OutputFileError& e) {
    throw SuiteIoError(e.what());
  }
}

RunList load_run_list(const fs::path& out_dir, int submission) {
  const fs::path file = run_list_path(out_dir, submission);
  try {
    RunList list = list_from(nlohmann::json::parse(support::read_input_file(file.string())));
    list.options.out_dir = out_dir;  // the folder as this machine sees it
    return list;
  } catch (const std::exception& e) {
    throw std::runtime_error(file.string() + ": not a run list: " + e.what());
  }
}

std::vector<int> submissions(const fs::path& out_dir) {
  std::vector<int> numbers;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(slurm_dir(out_dir), ec)) {
    const std::string name = entry.path().filename().string();
    const std::string prefix = "submission-";
    if (name.rfind(prefix, 0) != 0 || entry.path().extension() != ".json") continue;
    try {
      numbers.push_back(std::stoi(name.substr(prefix.size())));
    } catch (const std::exception&) {
    }
  }
  std::sort(numbers.begin(), numbers.end());
  return numbers;
}

}  // namespace lookahead::suite
