// Run-list slicing, the run list file, and merging the array tasks' shards into the results
// (each run once; a task that never finished is named as the reason for its missing runs).
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <set>

#include "run_list.hpp"
#include "slurm.hpp"
#include "slurm_backend.hpp"
#include "slurm_tasks.hpp"

namespace lookahead::suite {
namespace {

namespace fs = std::filesystem;

struct Scratch {
  Scratch() {
    path = fs::temp_directory_path() / ("lookahead-suite-unit-" + std::to_string(::getpid()));
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  fs::path path;
};

RunOptions options_with(std::size_t problems, const std::vector<std::string>& configs,
                        const fs::path& out) {
  RunOptions o;
  o.out_dir = out;
  for (std::size_t i = 0; i < problems; ++i) {
    Problem p;
    p.domain = "line";
    p.name = "p0" + std::to_string(i + 1) + ".pddl";
    p.problem_file = "/problems/line/" + p.name;
    p.domain_file = "/problems/line/domain.pddl";
    p.size = static_cast<long>(i + 1);
    p.objects = static_cast<int>(i + 2);
    p.order = i;
    o.problems.push_back(p);
  }
  for (const auto& name : configs) o.configs.push_back(*find_builtin_config(name));
  o.time_limit_s = 20;
  o.memory_limit_mb = 1024;
  o.planner = "/opt/planner";
  o.validator = "/opt/validator";
  return o;
}

std::vector<RunRef> all_runs(const RunOptions& o) {
  std::vector<RunRef> runs;
  for (const auto& p : o.problems) {
    for (const auto& c : o.configs) runs.push_back({&p, &c});
  }
  return runs;
}

TEST(RunList, SlicesCoverEveryRunExactlyOnce) {
  EXPECT_EQ(slice_bounds(10, 3, 0), (std::pair<std::size_t, std::size_t>{0, 3}));
  EXPECT_EQ(slice_bounds(10, 3, 3), (std::pair<std::size_t, std::size_t>{9, 10}));
  EXPECT_EQ(slice_bounds(10, 3, 4), (std::pair<std::size_t, std::size_t>{10, 10}));
  EXPECT_EQ(slice_bounds(10, 0, 2), (std::pair<std::size_t, std::size_t>{2, 3}));  // 0 means 1
  for (std::size_t n : {1u, 7u, 12u, 500u}) {
    for (std::size_t k : {1u, 2u, 5u, 13u}) {
      std::vector<int> seen(n, 0);
      const std::size_t tasks = (n + k - 1) / k;
      for (std::size_t t = 0; t < tasks; ++t) {
        auto [b, e] = slice_bounds(n, k, t);
        EXPECT_LE(e - b, k);
        for (std::size_t i = b; i < e; ++i) ++seen[i];
      }
      for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(seen[i], 1) << n << " " << k << " " << i;
    }
  }
}

TEST(RunList, RoundTripsThroughItsFileAndSlicesTheRuns) {
  Scratch s;
  RunOptions o = options_with(5, {"default", "optimal"}, s.path);
  auto runs = all_runs(o);
  runs.erase(runs.begin() + 1);  // one already done: 9 runs left
  RunList list = make_run_list(3, o, runs, 4);
  ASSERT_EQ(list.task_count(), 3u);
  write_run_list(list);
  EXPECT_EQ(submissions(s.path), std::vector<int>{3});
  RunList back = load_run_list(s.path, 3);
  EXPECT_EQ(back.options.time_limit_s, 20);
  EXPECT_EQ(back.options.memory_limit_mb, 1024u);
  EXPECT_EQ(back.options.planner, fs::path("/opt/planner"));
  ASSERT_EQ(back.runs.size(), 9u);
  auto last = back.slice(2);
  ASSERT_EQ(last.size(), 1u);
  EXPECT_EQ(last[0].problem->name, "p05.pddl");
  EXPECT_EQ(last[0].config->name, "optimal");
  auto first = back.slice(0);
  ASSERT_EQ(first.size(), 4u);
  EXPECT_EQ(first[0].config->name, "default");
  EXPECT_EQ(first[1].problem->name, "p02.pddl");  // p01/optimal was left out
  EXPECT_EQ(first[1].config->name, "default");
  EXPECT_EQ(first[0].config->planner_args, find_builtin_config("default")->planner_args);
  EXPECT_TRUE(back.slice(3).empty());
}

TEST(RunList, MalformedRunListNamesTheFile) {
  Scratch s;
  fs::create_directories(slurm_dir(s.path));
  std::ofstream(run_list_path(s.path, 1)) << "{\"submission\": 1}";
  try {
    load_run_list(s.path, 1);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("submission-1.json: not a run list"), std::string::npos)
        << e.what();
  }
}

// A record as a task writes it: its receipt in the run folder, then its row in the shard.
void task_records(const fs::path& out, int submission, std::size_t task,
                  const std::vector<RunRef>& runs) {
  ResultStore shard(task_dir(out, submission, task), true, out);
  for (const auto& run : runs) {
    RunRecord r{};
    r.domain = run.problem->domain;
    r.problem = run.problem->name;
    r.config = run.config->name;
    r.status = RunStatus::solved;
    r.cost = 3;
    fs::create_directories(run_folder(out, r.domain, r.config, r.problem));
    write_receipt(out, r);
    shard.append(r);
  }
}

TEST(Collect, MergesShardsOnceAndNamesWhyRunsAreMissing) {
  Scratch s;
  RunOptions o = options_with(4, {"default"}, s.path);
  RunList list = make_run_list(1, o, all_runs(o), 1);  // 4 tasks of one run
  write_run_list(list);
  write_job_id(s.path, 1, "41");
  // Task 0 and 1 finished; task 2 started and was cancelled mid-run; task 3 never started.
  for (std::size_t t = 0; t < 2; ++t) {
    mark_task_started(task_dir(s.path, 1, t), "41");
    task_records(s.path, 1, t, list.slice(t));
    mark_task_finished(task_dir(s.path, 1, t), 1, false);
  }
  mark_task_started(task_dir(s.path, 1, 2), "41");
  fs::create_directories(slurm_dir(s.path) / "logs" / "1");
  std::ofstream(slurm_dir(s.path) / "logs" / "1" / "2.log")
      << "suite: 0/1 runs\nslurmstepd: error: *** JOB 43 ON vm CANCELLED AT 2026-12-16T23:40:01 ***\n";

  ResultStore store(s.path);
  CollectSummary first = collect(s.path, store, false);
  EXPECT_EQ(first.merged, 2u);
  EXPECT_EQ(store.records().size(), 2u);
  ASSERT_EQ(first.missing.size(), 2u);
  std::set<std::string> reasons;
  for (const auto& m : first.missing) reasons.insert(m.reason);
  EXPECT_TRUE(reasons.count("job 41 task 3 never started (cancelled before it ran)")) << *reasons.begin();
  EXPECT_TRUE(reasons.count("job 41 task 2 started on " + [] {
    char host[256] = {};
    ::gethostname(host, sizeof host - 1);
    return std::string(host);
  }() + " but did not finish: *** JOB 43 ON vm CANCELLED AT 2026-12-16T23:40:01 ***"));
  auto lines = describe_missing(first.missing, 10);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_NE(lines[0].find("1 run (line/p0"), std::string::npos) << lines[0];

  // Collecting again adds nothing; a reopened store sees each run once.
  CollectSummary second = collect(s.path, store, false);
  EXPECT_EQ(second.merged, 0u);
  ResultStore reopened(s.path);
  EXPECT_EQ(reopened.records().size(), 2u);
  EXPECT_EQ(load_results(s.path).size(), 2u);

  // A resubmission of the two missing runs: once they are in, nothing is missing.
  const auto every = all_runs(o);
  std::vector<RunRef> rest = {every[2], every[3]};
  RunList again = make_run_list(2, o, rest, 2);
  write_run_list(again);
  write_job_id(s.path, 2, "44");
  mark_task_started(task_dir(s.path, 2, 0), "44");
  task_records(s.path, 2, 0, again.slice(0));
  mark_task_finished(task_dir(s.path, 2, 0), 2, false);
  CollectSummary third = collect(s.path, reopened, false);
  EXPECT_EQ(third.merged, 2u);
  EXPECT_TRUE(third.missing.empty());
  EXPECT_EQ(load_results(s.path).size(), 4u);
}

TEST(Collect, ShardRowWithoutItsReceiptIsNotMerged) {
  Scratch s;
  RunOptions o = options_with(2, {"default"}, s.path);
  RunList list = make_run_list(1, o, all_runs(o), 2);
  write_run_list(list);
  write_job_id(s.path, 1, "7");
  mark_task_started(task_dir(s.path, 1, 0), "7");
  task_records(s.path, 1, 0, list.slice(0));
  mark_task_finished(task_dir(s.path, 1, 0), 2, false);
  fs::remove(run_folder(s.path, "line", "default", "p02.pddl") / "run.json");
  ResultStore store(s.path);
  CollectSummary summary = collect(s.path, store, false);
  EXPECT_EQ(summary.merged, 1u);
  ASSERT_EQ(summary.missing.size(), 1u);
  EXPECT_EQ(summary.missing[0].reason, "job 7 task 0 finished without a complete record of this run");
}

TEST(SlurmRequest, DerivedFromThePerRunLimitsWithAMargin) {
  // 4 runs of at most 20 s + 2.5 s kill margin + 20 s validation, x 1.25, + 60 s start-up.
  SlurmRequest r = slurm_request(20, 20, 4096, 4);
  EXPECT_EQ(r.time_s, 213 + 60);
  EXPECT_EQ(r.memory_mb, 4096u + 409u);
  EXPECT_EQ(slurm_request(300, 300, 1000, 1).memory_mb, 1256u);  // at least 256 MB headroom
  EXPECT_EQ(slurm_time_text(114), "1:54");
  EXPECT_EQ(slurm_time_text(90061), "1-01:01:01");
  ArrayJob job{"/out/slurm/submission-2.sh", "/out/slurm/logs/2", "suite-out", 500, r};
  SlurmOptions options;
  options.partition = "short";
  options.array_limit = 40;
  options.extra = {"--account=planning", "--qos=low"};
  auto args = sbatch_arguments(job, options);
  auto has = [&args](const std::string& a) {
    return std::find(args.begin(), args.end(), a) != args.end();
  };
  EXPECT_TRUE(has("--array=0-499%40"));  // one job, 500 array tasks
  EXPECT_TRUE(has("--time=4:33"));
  EXPECT_TRUE(has("--mem=4505M"));
  EXPECT_TRUE(has("--partition=short"));
  EXPECT_TRUE(has("--account=planning"));
  EXPECT_TRUE(has("--qos=low"));
  EXPECT_TRUE(has("--output=/out/slurm/logs/2/%a.log"));
  EXPECT_EQ(args.back(), "/out/slurm/submission-2.sh");
}

}  // namespace
}  // namespace lookahead::suite
