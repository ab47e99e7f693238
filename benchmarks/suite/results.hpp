// One run's outcome and the results files of a suite directory.
//
// Every finished run is appended at once to DIR/results.jsonl (the record of truth) and to
// DIR/results.csv, each line written with a single write() and fsync'd, so that a runner
// killed at any moment leaves at most one torn last line, which loading ignores. Resuming
// reads the JSON lines and skips (domain, problem, config) triples already there, except rows
// whose run folder lacks its receipt (DIR/runs/.../run.json, written before the row): those
// are dropped and redone. A failure to write the suite's own files throws SuiteIoError, never
// a verdict.
#pragma once

#include <cstdint>
#include <filesystem>
#include <mutex>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include <nlohmann/json.hpp>

namespace lookahead::suite {

// The suite could not write its own files (full disk, lost folder): the run stops, nothing
// about the planner is concluded from it.
class SuiteIoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The statuses of issue 4, in one place.
enum class RunStatus { solved, unsolvable, timeout, memout, invalid, error };
std::string to_string(RunStatus status);
std::optional<RunStatus> parse_run_status(const std::string& text);

struct RunRecord {
  std::string domain;
  std::string problem;
  std::string config;
  RunStatus status = RunStatus::error;
  int exit_code = 0;
  std::optional<long> plan_length;
  std::optional<double> cost;
  std::optional<long> expansions;
  std::optional<long> generations;
  std::optional<long> evaluations;
  std::optional<double> parse_time;
  std::optional<double> ground_time;
  std::optional<double> search_time;
  double total_time = 0;  // the planner's own total when it reports one, else wall_time
  double wall_time = 0;   // measured by the runner: what the report compares, so that ours
                          // and external planners are timed alike
  std::optional<std::uint64_t> peak_memory_kb;
  std::optional<long> size;  // number in the problem's name
  int objects = 0;
  std::optional<long> ground_operators;  // from our planner's statistics
  double time_limit = 0;
  std::uint64_t memory_limit_mb = 0;
  std::string note;  // why it failed, in words (empty when solved)
};

using RunKey = std::tuple<std::string, std::string, std::string>;  // domain, problem, config
inline RunKey key_of(const RunRecord& r) { return {r.domain, r.problem, r.config}; }

nlohmann::json to_json(const RunRecord& r);
RunRecord record_from_json(const nlohmann::json& j);  // throws nlohmann::json::exception
const std::vector<std::string>& csv_columns();
std::string to_csv_line(const RunRecord& r);  // with the trailing newline

// Reads DIR/results.jsonl (missing file: no records). Unparsable lines (a torn last line)
// are skipped; later records of the same key replace earlier ones.
std::vector<RunRecord> load_results(const std::filesystem::path& dir);

// DIR/runs/DOMAIN/CONFIG/PROBLEM_STEM: where a run keeps its command, logs, plan and receipt.
std::filesystem::path run_folder(const std::filesystem::path& out_dir, const std::string& domain,
                                 const std::string& config, const std::string& problem);
// The receipt: the record as JSON in the run folder, written (checked, fsync'd) before the
// results row. A row without a matching receipt was not completely written.
std::filesystem::path receipt_path(const std::filesystem::path& out_dir, const RunRecord& r);
void write_receipt(const std::filesystem::path& out_dir, const RunRecord& r);  // SuiteIoError
bool has_receipt(const std::filesystem::path& out_dir, const RunRecord& r);

class ResultStore {
 public:
  // Creates DIR if needed, loads what is there, drops rows whose receipt under `runs_root`
  // is missing (when `check_receipts`; the files are rewritten without them) and repairs the
  // CSV from the JSON lines when an interruption left it behind. Throws SuiteIoError.
  explicit ResultStore(std::filesystem::path dir, bool check_receipts = true,
                       std::filesystem::path runs_root = {});
  bool contains(const RunKey& key) const;
  const std::vector<RunRecord>& records() const { return records_; }
  // Rows dropped on loading because their files were incomplete (to be redone).
  const std::vector<RunKey>& dropped() const { return dropped_; }
  void append(const RunRecord& record);  // thread-safe, durable when it returns; SuiteIoError
  // Many rows with one write and one fsync per file (merging shards).
  void append_all(const std::vector<RunRecord>& records);

 private:
  void drop_incomplete(const std::filesystem::path& runs_root);
  void repair_csv();
  std::filesystem::path dir_;
  std::vector<RunRecord> records_;
  std::vector<RunKey> dropped_;
  std::set<RunKey> keys_;
  mutable std::mutex mutex_;
};

}  // namespace lookahead::suite
