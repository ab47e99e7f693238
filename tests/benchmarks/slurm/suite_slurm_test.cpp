// The suite's Slurm back end against a real one-node cluster (started by run_slurm_tests.sh;
// SLURM_CONF points at it): the same results as a local run, one array job for a large
// suite, and a task cancelled mid-run redone on resume without counting anything twice.
#include <gtest/gtest.h>

#include <map>
#include <functional>
#include <set>

#include "suite_test_support.hpp"

namespace suite_test {
namespace {

std::string slurm_program(const std::string& name) {
  for (const char* dir : {"/usr/bin", "/usr/local/bin", "/bin"}) {
    fs::path candidate = fs::path(dir) / name;
    if (fs::exists(candidate)) return candidate.string();
  }
  return name;
}

// The array job's tasks still in the queue (empty when none).
std::string queued_tasks(const std::string& job, const fs::path& scratch) {
  auto result = run_command({slurm_program("squeue"), "--noheader", "--array", "--jobs=" + job,
                             "--format=%i %T"},
                            scratch);
  return result.exit_code == 0 ? result.out : "";
}

bool wait_until(const std::function<bool()>& done, double seconds) {
  auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (!done()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  return true;
}

std::string job_of(const fs::path& out, int submission) {
  return read_lines(out / "slurm" / ("submission-" + std::to_string(submission) + ".job")).at(0);
}

class SuiteSlurm : public ::testing::Test {
 protected:
  void SetUp() override {
    if (std::getenv("SLURM_CONF") == nullptr) {
      FAIL() << "SLURM_CONF is not set: run through tests/benchmarks/slurm/run_slurm_tests.sh";
    }
  }
};

TEST_F(SuiteSlurm, SubmittedSuiteEqualsTheLocalOne) {
  TempDir dir("slurm-equal");
  const fs::path ipc = fs::path(LOOKAHEAD_SOURCE_DIR) / "benchmarks" / "ipc";
  const fs::path suite = write_suite(dir.path, "domains " + (ipc / "blocks").string() + " " +
                                                   (ipc / "gripper").string() +
                                                   "\nproblems-per-domain 2\ntime-limit 60\n"
                                                   "memory-limit 2048\nconfig default\nconfig optimal\n");
  auto local = run_suite(dir.path, {"--suite", suite.string(), "--out",
                                    (dir.path / "local").string(), "--jobs", "2"});
  ASSERT_EQ(local.exit_code, 0) << local.err;
  auto slurm = run_suite(dir.path, {"--suite", suite.string(), "--out",
                                    (dir.path / "slurm").string(), "--backend", "slurm",
                                    "--runs-per-task", "3"});
  ASSERT_EQ(slurm.exit_code, 0) << slurm.err;
  // 6 problems (line, blocks, gripper: 2 each) x 2 configurations: one array job of 4 tasks.
  EXPECT_NE(slurm.err.find(": 4 array tasks of 3 runs (--time="), std::string::npos) << slurm.err;
  EXPECT_FALSE(fs::exists(dir.path / "slurm" / "slurm" / "submission-2.json"));

  auto by_key = [](const fs::path& file) {
    std::map<std::string, nlohmann::json> records;
    for (const auto& r : read_jsonl(file)) {
      records[r.at("domain").get<std::string>() + "/" + r.at("problem").get<std::string>() +
              " " + r.at("config").get<std::string>()] = r;
    }
    return records;
  };
  auto here = by_key(dir.path / "local" / "results.jsonl");
  auto there = by_key(dir.path / "slurm" / "results.jsonl");
  ASSERT_EQ(here.size(), 12u);
  ASSERT_EQ(there.size(), here.size());
  EXPECT_EQ(read_lines(dir.path / "slurm" / "results.csv").size(), 13u);
  for (const auto& [key, r] : here) {
    ASSERT_TRUE(there.count(key)) << key;
    EXPECT_EQ(there[key].at("status"), r.at("status")) << key;
    EXPECT_EQ(there[key].at("cost"), r.at("cost")) << key;
    EXPECT_EQ(there[key].at("plan_length"), r.at("plan_length")) << key;
    EXPECT_EQ(there[key].at("expansions"), r.at("expansions")) << key;
  }
  // A rerun has nothing to submit.
  auto again = run_suite(dir.path, {"--suite", suite.string(), "--out",
                                    (dir.path / "slurm").string(), "--backend", "slurm"});
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.err.find("0 runs done (0 solved), 12 already in"), std::string::npos) << again.err;
  EXPECT_EQ(again.err.find("submitted job"), std::string::npos) << again.err;
}

TEST_F(SuiteSlurm, CancelledTaskIsRedoneOnResumeAndNothingCountsTwice) {
  TempDir dir("slurm-cancel");
  const fs::path suite = write_suite(dir.path, "config nap = command " + fake("slow-first:15") + "\n");
  const fs::path out = dir.path / "out";
  const std::vector<std::string> args = {"--suite", suite.string(), "--out", out.string(),
                                         "--backend", "slurm", "--runs-per-task", "1"};
  std::vector<std::string> no_wait = args;
  no_wait.push_back("--no-wait");
  auto submitted = run_suite(dir.path, no_wait);
  ASSERT_EQ(submitted.exit_code, 0) << submitted.err;
  const std::string job = job_of(out, 1);
  // Task 0 is in the middle of its run: cancel it.
  ASSERT_TRUE(wait_until([&] { return fs::exists(out / "runs" / "line" / "nap" / "p01" / "command"); },
                         120))
      << queued_tasks(job, dir.path);
  auto cancel = run_command({slurm_program("scancel"), job + "_0"}, dir.path);
  ASSERT_EQ(cancel.exit_code, 0) << cancel.err;
  ASSERT_TRUE(wait_until([&] { return queued_tasks(job, dir.path).empty(); }, 180));

  auto collected = run_command({suite_binary().string(), "collect", out.string()}, dir.path);
  EXPECT_EQ(collected.exit_code, 3) << collected.err;
  EXPECT_NE(collected.err.find("merged 2 runs"), std::string::npos) << collected.err;
  EXPECT_NE(collected.err.find("1 runs are missing"), std::string::npos) << collected.err;
  EXPECT_NE(collected.err.find("task 0 started on"), std::string::npos) << collected.err;
  EXPECT_EQ(read_jsonl(out / "results.jsonl").size(), 2u);

  auto resumed = run_suite(dir.path, args);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("1 runs of earlier jobs are missing and are submitted again"),
            std::string::npos)
      << resumed.err;
  EXPECT_NE(resumed.err.find("1 run (line/p01.pddl nap): job " + job + " task 0 started on"),
            std::string::npos)
      << resumed.err;
  EXPECT_NE(resumed.err.find("CANCELLED"), std::string::npos) << resumed.err;
  EXPECT_NE(resumed.err.find(": 1 array tasks of 1 run"), std::string::npos) << resumed.err;
  auto records = read_jsonl(out / "results.jsonl");
  ASSERT_EQ(records.size(), 3u);
  std::set<std::string> problems;
  for (const auto& r : records) {
    EXPECT_EQ(r.at("status"), "solved") << r.dump();
    problems.insert(r.at("problem").get<std::string>());
  }
  EXPECT_EQ(problems.size(), 3u);
  EXPECT_EQ(read_lines(out / "results.csv").size(), 4u);
}

// Resume works across back ends: runs done locally are not submitted, and runs a cancelled
// Slurm job left undone are run by a local resume, each run recorded once.
TEST_F(SuiteSlurm, ResumeCrossesBackEnds) {
  TempDir dir("slurm-cross");
  const fs::path out = dir.path / "out";
  const std::string a = "config a = command " + fake("good") + "\n";
  const std::string b = "config b = command " + fake("good") + "\n";
  const std::string c = "config c = command " + fake("slow:3") + "\n";
  auto keys_of = [&] {
    std::set<std::string> keys;
    const auto records = read_jsonl(out / "results.jsonl");
    for (const auto& r : records) {
      EXPECT_EQ(r.at("status"), "solved") << r.dump();
      keys.insert(r.at("problem").get<std::string>() + " " + r.at("config").get<std::string>());
    }
    EXPECT_EQ(keys.size(), records.size()) << "a run recorded twice";
    return keys;
  };
  const fs::path suite = write_suite(dir.path, a);
  auto local = run_suite(dir.path, {"--suite", suite.string(), "--out", out.string()});
  ASSERT_EQ(local.exit_code, 0) << local.err;
  ASSERT_EQ(keys_of().size(), 3u);

  write_suite(dir.path, a + b);
  auto slurm = run_suite(dir.path, {"--suite", suite.string(), "--out", out.string(),
                                    "--backend", "slurm", "--runs-per-task", "1"});
  ASSERT_EQ(slurm.exit_code, 0) << slurm.err;
  EXPECT_NE(slurm.err.find(": 3 array tasks of 1 run"), std::string::npos) << slurm.err;
  EXPECT_NE(slurm.err.find("3 already in"), std::string::npos) << slurm.err;
  ASSERT_EQ(keys_of().size(), 6u);

  write_suite(dir.path, a + b + c);
  auto submitted = run_suite(dir.path, {"--suite", suite.string(), "--out", out.string(),
                                        "--backend", "slurm", "--runs-per-task", "3",
                                        "--no-wait"});
  ASSERT_EQ(submitted.exit_code, 0) << submitted.err;
  const std::string job = job_of(out, 2);
  ASSERT_EQ(run_command({slurm_program("scancel"), job}, dir.path).exit_code, 0);
  ASSERT_TRUE(wait_until([&] { return queued_tasks(job, dir.path).empty(); }, 180));
  auto resumed = run_suite(dir.path, {"--suite", suite.string(), "--out", out.string()});
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  const auto keys = keys_of();
  EXPECT_EQ(keys.size(), 9u);
  for (const char* problem : {"p01.pddl", "p02.pddl", "p03.pddl"}) {
    EXPECT_TRUE(keys.count(std::string(problem) + " c")) << problem;
  }
  EXPECT_EQ(read_lines(out / "results.csv").size(), 10u);
}

TEST_F(SuiteSlurm, LargeSuiteIsOneArrayJob) {
  TempDir dir("slurm-array");
  const fs::path ipc = fs::path(LOOKAHEAD_SOURCE_DIR) / "benchmarks" / "ipc";
  const fs::path suite = dir.path / "big.suite";
  write_file(suite, "domains " + ipc.string() + "\nconfig default\ntime-limit 20\n");
  const fs::path out = dir.path / "out";
  auto submitted = run_suite(dir.path, {"--suite", suite.string(), "--out", out.string(),
                                        "--backend", "slurm", "--no-wait", "--array-limit", "1"});
  ASSERT_EQ(submitted.exit_code, 0) << submitted.err;
  const std::string job = job_of(out, 1);
  const std::string queue = queued_tasks(job, dir.path);
  run_command({slurm_program("scancel"), job}, dir.path);
  std::set<std::string> jobs;
  std::size_t tasks = 0;
  std::istringstream in(queue);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    ++tasks;
    jobs.insert(line.substr(0, line.find('_')));
  }
  EXPECT_GE(tasks, 500u) << queue.substr(0, 500);
  EXPECT_EQ(jobs, std::set<std::string>{job});
  EXPECT_NE(submitted.err.find(": " + std::to_string(tasks) + " array tasks of 1 run"),
            std::string::npos)
      << submitted.err;
  ASSERT_TRUE(wait_until([&] { return queued_tasks(job, dir.path).empty(); }, 120));
}

}  // namespace
}  // namespace suite_test
