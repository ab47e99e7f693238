#include "results.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <system_error>

#include "lookahead/support/output_file.hpp"

namespace lookahead::suite {

namespace fs = std::filesystem;

std::string to_string(RunStatus status) {
  switch (status) {
    case RunStatus::solved: return "solved";
    case RunStatus::unsolvable: return "unsolvable";
    case RunStatus::timeout: return "timeout";
    case RunStatus::memout: return "memout";
    case RunStatus::invalid: return "invalid";
    case RunStatus::error: return "error";
  }
  return "error";
}

std::optional<RunStatus> parse_run_status(const std::string& text) {
  for (RunStatus s : {RunStatus::solved, RunStatus::unsolvable, RunStatus::timeout,
                      RunStatus::memout, RunStatus::invalid, RunStatus::error}) {
    if (to_string(s) == text) return s;
  }
  return std::nullopt;
}

namespace {

template <typename T>
nlohmann::json optional_json(const std::optional<T>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

template <typename T>
std::optional<T> optional_from(const nlohmann::json& j, const char* key) {
  auto it = j.find(key);
  if (it == j.end() || it->is_null()) return std::nullopt;
  return it->get<T>();
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + "\"";
}

std::string number_text(double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.6g", v);
  return buffer;
}

template <typename T>
std::string optional_text(const std::optional<T>& v) {
  if (!v) return "";
  if constexpr (std::is_floating_point_v<T>) {
    return number_text(*v);
  } else {
    return std::to_string(*v);
  }
}

// First three fields of a CSV line (domain, problem, config), honouring quotes.
std::optional<RunKey> csv_key(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size() && fields.size() < 3; ++i) {
    char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        field += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.push_back(field);
      field.clear();
    } else {
      field += c;
    }
  }
  if (fields.size() < 3) return std::nullopt;
  return RunKey{fields[0], fields[1], fields[2]};
}

// Cuts a torn last line (no newline at the end) left by a killed runner.
void drop_torn_tail(const fs::path& file) {
  if (!fs::exists(file)) return;
  // A device or FIFO in place of a results file could be read forever.
  if (!fs::is_regular_file(file)) throw SuiteIoError(file.string() + ": not a regular file");
  std::ifstream in(file, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (text.empty() || text.back() == '\n') return;
  auto last_newline = text.rfind('\n');
  fs::resize_file(file, last_newline == std::string::npos ? 0 : last_newline + 1);
}

}  // namespace

nlohmann::json to_json(const RunRecord& r) {
  return nlohmann::json{{"domain", r.domain},
                        {"problem", r.problem},
                        {"config", r.config},
                        {"status", to_string(r.status)},
                        {"exit_code", r.exit_code},
                        {"plan_length", optional_json(r.plan_length)},
                        {"cost", optional_json(r.cost)},
                        {"expansions", optional_json(r.expansions)},
                        {"generations", optional_json(r.generations)},
                        {"evaluations", optional_json(r.evaluations)},
                        {"parse_time", optional_json(r.parse_time)},
                        {"ground_time", optional_json(r.ground_time)},
                        {"search_time", optional_json(r.search_time)},
                        {"total_time", r.total_time},
                        {"wall_time", r.wall_time},
                        {"peak_memory_kb", optional_json(r.peak_memory_kb)},
                        {"size", optional_json(r.size)},
                        {"objects", r.objects},
                        {"ground_operators", optional_json(r.ground_operators)},
                        {"time_limit", r.time_limit},
                        {"memory_limit_mb", r.memory_limit_mb},
                        {"note", r.note}};
}

RunRecord record_from_json(const nlohmann::json& j) {
  RunRecord r;
  r.domain = j.at("domain").get<std::string>();
  r.problem = j.at("problem").get<std::string>();
  r.config = j.at("config").get<std::string>();
  auto status = parse_run_status(j.at("status").get<std::string>());
  if (!status) throw std::invalid_argument("unknown status " + j.at("status").dump());
  r.status = *status;
  r.exit_code = j.value("exit_code", 0);
  r.plan_length = optional_from<long>(j, "plan_length");
  r.cost = optional_from<double>(j, "cost");
  r.expansions = optional_from<long>(j, "expansions");
  r.generations = optional_from<long>(j, "generations");
  r.evaluations = optional_from<long>(j, "evaluations");
  r.parse_time = optional_from<double>(j, "parse_time");
  r.ground_time = optional_from<double>(j, "ground_time");
  r.search_time = optional_from<double>(j, "search_time");
  r.total_time = j.value("total_time", 0.0);
  r.wall_time = j.value("wall_time", 0.0);
  r.peak_memory_kb = optional_from<std::uint64_t>(j, "peak_memory_kb");
  r.size = optional_from<long>(j, "size");
  r.objects = j.value("objects", 0);
  r.ground_operators = optional_from<long>(j, "ground_operators");
  r.time_limit = j.value("time_limit", 0.0);
  r.memory_limit_mb = j.value("memory_limit_mb", std::uint64_t{0});
  r.note = j.value("note", std::string());
  return r;
}

const std::vector<std::string>& csv_columns() {
  static const std::vector<std::string> columns = {
      "domain",      "problem",     "config",      "status",      "exit_code",
      "plan_length", "cost",        "expansions",  "generations", "evaluations",
      "parse_time",  "ground_time", "search_time", "total_time",  "wall_time",
      "peak_memory_kb", "size",     "objects",     "ground_operators", "time_limit",
      "memory_limit_mb", "note"};
  return columns;
}

std::string to_csv_line(const RunRecord& r) {
  std::vector<std::string> f = {csv_field(r.domain),
                                csv_field(r.problem),
                                csv_field(r.config),
                                to_string(r.status),
                                std::to_string(r.exit_code),
                                optional_text(r.plan_length),
                                optional_text(r.cost),
                                optional_text(r.expansions),
                                optional_text(r.generations),
                                optional_text(r.evaluations),
                                optional_text(r.parse_time),
                                optional_text(r.ground_time),
                                optional_text(r.search_time),
                                number_text(r.total_time),
                                number_text(r.wall_time),
                                optional_text(r.peak_memory_kb),
                                optional_text(r.size),
                                std::to_string(r.objects),
                                optional_text(r.ground_operators),
                                number_text(r.time_limit),
                                std::to_string(r.memory_limit_mb),
                                csv_field(r.note)};
  std::string line;
  for (std::size_t i = 0; i < f.size(); ++i) line += (i ? "," : "") + f[i];
  return line + "\n";
}

std::vector<RunRecord> load_results(const fs::path& dir) {
  std::vector<RunRecord> records;
  std::ifstream in(dir / "results.jsonl");
  if (!in) return records;
  std::map<RunKey, std::size_t> index;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    try {
      RunRecord r = record_from_json(nlohmann::json::parse(line));
      auto [it, inserted] = index.emplace(key_of(r), records.size());
      if (inserted) {
        records.push_back(std::move(r));
      } else {
        records[it->second] = std::move(r);
      }
    } catch (const std::exception&) {
      // A torn line from an interrupted run: that run is simply redone.
    }
  }
  return records;
}

fs::path run_folder(const fs::path& out_dir, const std::string& domain, const std::string& config,
                    const std::string& problem) {
  return out_dir / "runs" / domain / config / fs::path(problem).stem();
}

fs::path receipt_path(const fs::path& out_dir, const RunRecord& r) {
  return run_folder(out_dir, r.domain, r.config, r.problem) / "run.json";
}

void write_receipt(const fs::path& out_dir, const RunRecord& r) {
  try {
    support::write_output_file(receipt_path(out_dir, r).string(), to_json(r).dump(2) + "\n");
  } catch (const support::OutputFileError& e) {
    throw SuiteIoError(e.what());
  }
}

bool has_receipt(const fs::path& out_dir, const RunRecord& r) {
  std::ifstream in(receipt_path(out_dir, r));
  if (!in) return false;
  try {
    RunRecord receipt = record_from_json(nlohmann::json::parse(in));
    return key_of(receipt) == key_of(r) && receipt.status == r.status;
  } catch (const std::exception&) {
    return false;
  }
}

namespace {

void append_line(const fs::path& file, const std::string& line) {
  int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  auto fail = [&file](int error) {
    throw SuiteIoError("cannot write " + file.string() + ": " + std::strerror(error));
  };
  if (fd < 0) fail(errno);
  std::size_t written = 0;
  while (written < line.size()) {
    ssize_t n = ::write(fd, line.data() + written, line.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      int e = errno;
      ::close(fd);
      fail(e);
    }
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 && errno != EINVAL) {
    int e = errno;
    ::close(fd);
    fail(e);
  }
  if (::close(fd) != 0) fail(errno);
}

std::string csv_header() {
  std::string header;
  for (std::size_t i = 0; i < csv_columns().size(); ++i) {
    header += (i ? "," : "") + csv_columns()[i];
  }
  return header + "\n";
}

void rewrite(const fs::path& file, const std::string& text) {
  try {
    support::write_output_file(file.string(), text);
  } catch (const support::OutputFileError& e) {
    throw SuiteIoError(e.what());
  }
}

}  // namespace

ResultStore::ResultStore(fs::path dir, bool check_receipts, fs::path runs_root)
    : dir_(std::move(dir)) {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) throw SuiteIoError("cannot create " + dir_.string() + ": " + ec.message());
  try {
    drop_torn_tail(dir_ / "results.jsonl");
    drop_torn_tail(dir_ / "results.csv");
  } catch (const fs::filesystem_error& e) {
    throw SuiteIoError(e.what());
  }
  records_ = load_results(dir_);
  if (check_receipts) drop_incomplete(runs_root.empty() ? dir_ : runs_root);
  for (const auto& r : records_) keys_.insert(key_of(r));
  repair_csv();
}

void ResultStore::drop_incomplete(const fs::path& runs_root) {
  std::vector<RunRecord> kept;
  for (auto& r : records_) {
    if (has_receipt(runs_root, r)) {
      kept.push_back(std::move(r));
    } else {
      dropped_.push_back(key_of(r));
    }
  }
  records_ = std::move(kept);
  if (dropped_.empty()) return;
  std::string jsonl;
  std::string csv = csv_header();
  for (const auto& r : records_) {
    jsonl += to_json(r).dump() + "\n";
    csv += to_csv_line(r);
  }
  rewrite(dir_ / "results.jsonl", jsonl);
  rewrite(dir_ / "results.csv", csv);
}

void ResultStore::repair_csv() {
  const fs::path csv = dir_ / "results.csv";
  std::set<RunKey> in_csv;
  bool has_header = false;
  {
    std::ifstream in(csv);
    std::string line;
    while (std::getline(in, line)) {
      if (!has_header) {
        has_header = true;
        continue;
      }
      if (auto k = csv_key(line)) in_csv.insert(*k);
    }
  }
  if (!has_header) append_line(csv, csv_header());
  for (const auto& r : records_) {
    if (!in_csv.count(key_of(r))) append_line(csv, to_csv_line(r));
  }
}

bool ResultStore::contains(const RunKey& key) const {
  std::lock_guard lock(mutex_);
  return keys_.count(key) > 0;
}

void ResultStore::append(const RunRecord& record) { append_all({record}); }

void ResultStore::append_all(const std::vector<RunRecord>& records) {
  if (records.empty()) return;
  std::string jsonl;
  std::string csv;
  for (const auto& r : records) {
    jsonl += to_json(r).dump() + "\n";
    csv += to_csv_line(r);
  }
  std::lock_guard lock(mutex_);
  append_line(dir_ / "results.jsonl", jsonl);
  append_line(dir_ / "results.csv", csv);
  for (const auto& r : records) {
    keys_.insert(key_of(r));
    records_.push_back(r);
  }
}

}  // namespace lookahead::suite
