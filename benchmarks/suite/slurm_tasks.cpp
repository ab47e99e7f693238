#include "slurm_tasks.hpp"

#include <unistd.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "lookahead/support/output_file.hpp"
#include "results.hpp"
#include "run_list.hpp"

namespace lookahead::suite {

namespace fs = std::filesystem;

namespace {

void write_json(const fs::path& file, const nlohmann::json& j) {
  std::error_code ec;
  fs::create_directories(file.parent_path(), ec);
  try {
    support::write_output_file(file.string(), j.dump() + "\n");
  } catch (const support::OutputFileError& e) {
    throw SuiteIoError(e.what());
  }
}

std::optional<nlohmann::json> read_json(const fs::path& file) {
  std::ifstream in(file);
  if (!in) return std::nullopt;
  try {
    return nlohmann::json::parse(in);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

std::string host_name() {
  char buffer[256] = {};
  if (::gethostname(buffer, sizeof buffer - 1) != 0) return "?";
  return buffer;
}

}  // namespace

void mark_task_started(const fs::path& task_dir, const std::string& job_id) {
  write_json(task_dir / "started.json", {{"job", job_id}, {"host", host_name()}});
}

void mark_task_finished(const fs::path& task_dir, std::size_t ran, bool interrupted) {
  write_json(task_dir / "finished.json", {{"ran", ran}, {"interrupted", interrupted}});
}

std::optional<TaskMark> task_started(const fs::path& task_dir) {
  auto j = read_json(task_dir / "started.json");
  if (!j) return std::nullopt;
  return TaskMark{j->value("job", ""), j->value("host", ""), 0, false};
}

std::optional<TaskMark> task_finished(const fs::path& task_dir) {
  auto j = read_json(task_dir / "finished.json");
  if (!j) return std::nullopt;
  return TaskMark{"", "", j->value("ran", std::size_t{0}), j->value("interrupted", false)};
}

void write_job_id(const fs::path& out_dir, int submission, const std::string& id) {
  try {
    support::write_output_file(
        (slurm_dir(out_dir) / ("submission-" + std::to_string(submission) + ".job")).string(),
        id + "\n");
  } catch (const support::OutputFileError& e) {
    throw SuiteIoError(e.what());
  }
}

std::string read_job_id(const fs::path& out_dir, int submission) {
  std::ifstream in(slurm_dir(out_dir) / ("submission-" + std::to_string(submission) + ".job"));
  std::string id;
  in >> id;
  return id;
}

std::string slurm_end_line(const fs::path& log) {
  std::ifstream in(log);
  std::string line;
  std::string found;
  while (std::getline(in, line)) {
    auto start = line.find("*** ");
    if (start != std::string::npos && line.find(" ***", start + 4) != std::string::npos) {
      found = line.substr(start);
    }
  }
  return found;
}

}  // namespace lookahead::suite
