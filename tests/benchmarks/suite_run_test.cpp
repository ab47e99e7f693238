// `suite run`, `suite configs` and `suite list`, driven as a subprocess.
#include <gtest/gtest.h>

#include "suite_test_support.hpp"

namespace suite_test {
namespace {

TEST(SuiteConfigs, ListsDefaultOptimalAndEverySearchHeuristicPair) {
  TempDir dir("configs");
  auto result = run_command({suite_binary().string(), "configs"}, dir.path);
  ASSERT_EQ(result.exit_code, 0) << result.err;
  result.out = "\n" + result.out;
  for (const char* name :
       {"default ", "optimal ", "bfs-blind ", "astar-hmax ", "astar-lmcut ", "gbf-ff ",
        "lazy-gbf-hadd ", "ehc-ff ", "wastar-ff ", "lama-first ", "lama ", "lazy-gbf-ff-pref "}) {
    EXPECT_NE(result.out.find(std::string("\n") + name), std::string::npos) << name;
  }
  EXPECT_NE(result.out.find("--search lazy-gbf --heuristic ff --preferred"), std::string::npos);
  EXPECT_NE(result.out.find("--search astar --heuristic lmcut"), std::string::npos);
  EXPECT_NE(result.out.find("--alias lama-first"), std::string::npos);
}

TEST(SuiteRun, TinySuiteWithOurPlannerSolvesAndRecordsStatistics) {
  TempDir dir("ours");
  auto suite = write_suite(dir.path, "config default\nconfig optimal\ntime-limit 60\n");
  auto result = run_suite(dir.path, {"--suite", suite.string(), "--out", (dir.path / "out").string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  auto records = read_jsonl(dir.path / "out" / "results.jsonl");
  ASSERT_EQ(records.size(), 6u);
  for (const auto& r : records) {
    EXPECT_EQ(r.at("domain"), "line");
    EXPECT_EQ(r.at("status"), "solved") << r.dump();
    EXPECT_EQ(r.at("exit_code"), 0);
    const std::string problem = r.at("problem");
    const int n = problem[2] - '0';  // pNN.pddl: a line of n moves
    EXPECT_EQ(r.at("plan_length"), n) << r.dump();
    EXPECT_EQ(r.at("cost"), n) << r.dump();
    EXPECT_EQ(r.at("size"), n);
    EXPECT_EQ(r.at("objects"), n + 1);
    ASSERT_TRUE(r.at("expansions").is_number()) << r.dump();
    EXPECT_TRUE(r.at("generations").is_number());
    EXPECT_TRUE(r.at("evaluations").is_number());
    EXPECT_TRUE(r.at("search_time").is_number());
    EXPECT_GT(r.at("wall_time").get<double>(), 0.0);
    EXPECT_LT(r.at("wall_time").get<double>(), 60.0);
    EXPECT_EQ(r.at("time_limit"), 60.0);
  }
  auto csv = read_lines(dir.path / "out" / "results.csv");
  ASSERT_EQ(csv.size(), 7u);
  EXPECT_EQ(csv[0].rfind("domain,problem,config,status,exit_code,plan_length,cost,expansions,"
                         "generations,evaluations,parse_time,ground_time,search_time,total_time,",
                         0),
            0u);
  // Not a terminal: progress lines (the last one with the final counts), no bar.
  EXPECT_NE(result.err.find("suite: 6/6 runs, 6 solved, "), std::string::npos) << result.err;
  EXPECT_EQ(result.err.find('\r'), std::string::npos);
  EXPECT_EQ(result.err.find("[#"), std::string::npos);
}

TEST(SuiteRun, ExternalTemplateScriptCallingOurPlanner) {
  TempDir dir("external");
  auto suite = write_suite(
      dir.path, "config ours-wrapped = command " + (fixtures() / "external_ours.sh").string() +
                    " {planner} {domain} {problem} {plan}\n");
  auto result = run_suite(dir.path, {"--suite", suite.string(), "--out", (dir.path / "out").string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  auto records = read_jsonl(dir.path / "out" / "results.jsonl");
  ASSERT_EQ(records.size(), 3u);
  for (const auto& r : records) {
    EXPECT_EQ(r.at("config"), "ours-wrapped");
    EXPECT_EQ(r.at("status"), "solved") << r.dump();
    EXPECT_EQ(r.at("plan_length"), r.at("size"));
    // An external planner's statistics are unknown to the runner.
    EXPECT_TRUE(r.at("expansions").is_null());
    EXPECT_TRUE(r.at("search_time").is_null());
  }
}

TEST(SuiteRun, RunPastTheTimeLimitIsStoppedAndCountsAsTimeout) {
  TempDir dir("timeout");
  auto suite = write_suite(dir.path, "config sleeper = command " + fake("sleep") + "\n");
  auto start = std::chrono::steady_clock::now();
  auto result = run_suite(dir.path, {"--suite", suite.string(), "--problems-per-domain", "1",
                                     "--time-limit", "0.5", "--out", (dir.path / "out").string()});
  double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(result.exit_code, 0) << result.err;
  auto records = read_jsonl(dir.path / "out" / "results.jsonl");
  ASSERT_EQ(records.size(), 1u);
  EXPECT_EQ(records[0].at("status"), "timeout");
  EXPECT_GE(records[0].at("wall_time").get<double>(), 0.5);
  EXPECT_LT(records[0].at("wall_time").get<double>(), 3.0);
  EXPECT_LT(elapsed, 10.0);  // the sleeping child (120 s) was killed, not waited for
}

// An anytime planner that the limit stops is judged by its last plan written within the
// limit (IPC rules): PLAN.1 at once counts, PLAN.2 written after the limit does not.
TEST(SuiteRun, AnytimeRunEndedByTheLimitIsJudgedByItsPlansWrittenInTime) {
  TempDir dir("anytime");
  auto suite = write_suite(dir.path, "config anytime = command " + fake("anytime:2.2") + "\n" +
                                         "config late = command " + fake("slow:2.2") + "\n");
  auto result = run_suite(dir.path, {"--suite", suite.string(), "--problems-per-domain", "1",
                                     "--time-limit", "2", "--out", (dir.path / "out").string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  auto records = read_jsonl(dir.path / "out" / "results.jsonl");
  ASSERT_EQ(records.size(), 2u);
  for (const auto& r : records) {
    if (r.at("config") == "anytime") {
      EXPECT_EQ(r.at("status"), "solved") << r.dump();
      EXPECT_EQ(r.at("plan_length"), r.at("size")) << r.dump();
      EXPECT_NE(r.at("note").get<std::string>().find("within the time limit"), std::string::npos);
    } else {  // a plain plan written after the limit is no plan
      EXPECT_EQ(r.at("status"), "timeout") << r.dump();
      EXPECT_TRUE(r.at("plan_length").is_null()) << r.dump();
    }
  }
}

TEST(SuiteRun, RunPastTheMemoryLimitCountsAsMemoutWithAndWithoutAddressSpaceLimit) {
  for (const char* mode : {"on", "off"}) {
    TempDir dir(std::string("memout-") + mode);
    auto suite = write_suite(dir.path, "config hog = command " + fake("memory") + "\n");
    auto result = run_suite(dir.path, {"--suite", suite.string(), "--problems-per-domain", "1",
                                       "--memory-limit", "64", "--time-limit", "30",
                                       "--address-space-limit", mode, "--out",
                                       (dir.path / "out").string()});
    ASSERT_EQ(result.exit_code, 0) << result.err;
    auto records = read_jsonl(dir.path / "out" / "results.jsonl");
    ASSERT_EQ(records.size(), 1u);
    EXPECT_EQ(records[0].at("status"), "memout") << mode << ": " << records[0].dump();
    EXPECT_EQ(records[0].at("memory_limit_mb"), 64);
    if (std::string(mode) == "off") {
      // Only the watchdog can have stopped it.
      EXPECT_NE(records[0].at("note").get<std::string>().find("killed past the memory limit"),
                std::string::npos)
          << records[0].dump();
    }
  }
}

TEST(SuiteRun, InvalidPlanIsAFailureReportedLoudly) {
  TempDir dir("invalid");
  auto suite = write_suite(dir.path, "config liar = command " + fake("invalid") + "\n");
  // The validator is our planner (`planner validate`), or its stand-in before it exists.
  auto result = run_suite(dir.path, {"--suite", suite.string(), "--out", (dir.path / "out").string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  auto records = read_jsonl(dir.path / "out" / "results.jsonl");
  ASSERT_EQ(records.size(), 3u);
  for (const auto& r : records) {
    EXPECT_EQ(r.at("status"), "invalid") << r.dump();
    EXPECT_NE(r.at("note").get<std::string>().find("INVALID PLAN"), std::string::npos);
  }
  EXPECT_NE(result.err.find("INVALID PLAN"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("3 INVALID PLANS"), std::string::npos) << result.err;
}

TEST(SuiteRun, ExitCodesMapToStatuses) {
  TempDir dir("codes");
  auto suite = write_suite(dir.path,
                           "config unsolvable = command " + fake("exit:11") +
                               "\nconfig oom = command " + fake("exit:22") +
                               "\nconfig slow = command " + fake("exit:23") +
                               "\nconfig broken = command " + fake("exit:33") +
                               "\nconfig silent = command " + fake("no-plan") +
                               "\nconfig missing = command /nonexistent/planner {domain}\n");
  auto result = run_suite(dir.path, {"--suite", suite.string(), "--problems-per-domain", "1",
                                     "--out", (dir.path / "out").string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  auto records = read_jsonl(dir.path / "out" / "results.jsonl");
  ASSERT_EQ(records.size(), 6u);
  EXPECT_EQ(find_record(records, "p01.pddl", "unsolvable").at("status"), "unsolvable");
  EXPECT_EQ(find_record(records, "p01.pddl", "unsolvable").at("exit_code"), 11);
  EXPECT_EQ(find_record(records, "p01.pddl", "oom").at("status"), "memout");
  EXPECT_EQ(find_record(records, "p01.pddl", "slow").at("status"), "timeout");
  EXPECT_EQ(find_record(records, "p01.pddl", "broken").at("status"), "error");
  EXPECT_NE(find_record(records, "p01.pddl", "broken").at("note").get<std::string>().find(
                "fake planner exits 33"),
            std::string::npos);
  EXPECT_EQ(find_record(records, "p01.pddl", "silent").at("status"), "error");
  EXPECT_NE(find_record(records, "p01.pddl", "silent").at("note").get<std::string>().find(
                "no plan"),
            std::string::npos);
  EXPECT_EQ(find_record(records, "p01.pddl", "missing").at("status"), "error");
  EXPECT_EQ(find_record(records, "p01.pddl", "missing").at("exit_code"), 127);
}

TEST(SuiteRun, StopAfterFailureSkipsLargerProblemsOfThatConfigOnly) {
  TempDir dir("stop");
  auto suite = write_suite(dir.path, "stop-after-failure\nconfig weak = command " +
                                         fake("fail-after:1") + "\nconfig strong = command " +
                                         fake("good") + "\n");
  auto result = run_suite(dir.path, {"--suite", suite.string(), "--out", (dir.path / "out").string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  auto records = read_jsonl(dir.path / "out" / "results.jsonl");
  EXPECT_EQ(records.size(), 5u);
  EXPECT_EQ(find_record(records, "p01.pddl", "weak").at("status"), "solved");
  EXPECT_EQ(find_record(records, "p02.pddl", "weak").at("status"), "error");
  EXPECT_TRUE(find_record(records, "p03.pddl", "weak").is_null());
  EXPECT_EQ(find_record(records, "p03.pddl", "strong").at("status"), "solved");
  EXPECT_NE(result.err.find("1 skipped after a failure"), std::string::npos) << result.err;
}

TEST(SuiteRun, ParallelJobsRunTwoAtATimeAndEveryPairOnce) {
  TempDir dir("jobs");
  // Each run waits for the other configuration's run of the same problem to start: all
  // succeed only if two runs are in flight at once.
  const std::string meeting = (dir.path / "meeting").string();
  auto suite = write_suite(dir.path, "config a = command " + fake("pair:" + meeting) +
                                         "\nconfig b = command " + fake("pair:" + meeting) +
                                         "\n");
  auto result = run_suite(dir.path, {"--suite", suite.string(), "--jobs", "2", "--out",
                                     (dir.path / "out").string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  auto records = read_jsonl(dir.path / "out" / "results.jsonl");
  ASSERT_EQ(records.size(), 6u);
  for (const auto& r : records) EXPECT_EQ(r.at("status"), "solved") << r.dump();
}

TEST(SuiteRun, ProgressBarOnlyOnATerminal) {
  TempDir dir("tty");
  auto suite = write_suite(dir.path, "config good = command " + fake("good") + "\n");
  // `script` gives the runner a pseudo-terminal as stderr.
  std::string command = suite_binary().string() + " run --suite " + suite.string() + " --out " +
                        (dir.path / "out").string() + " --planner " + planner_for_tests().string();
  auto result = run_command({"/usr/bin/script", "-qec", command, "/dev/null"}, dir.path);
  ASSERT_EQ(result.exit_code, 0) << result.out << result.err;
  EXPECT_NE(result.out.find("3/3 runs, 3 solved"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("ETA"), std::string::npos);
  EXPECT_NE(result.out.find("[###"), std::string::npos) << result.out;
}

TEST(SuiteRun, ProgressLinesWhenNotATerminal) {
  TempDir dir("lines");
  auto suite = write_suite(dir.path, "config slow = command " + fake("slow") + "\n");
  auto result = run_suite(dir.path, {"--suite", suite.string(), "--out", (dir.path / "out").string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  // A line for the first run and the last (the runs are 0.4 s apart, lines at most every 2 s).
  EXPECT_NE(result.err.find("suite: 1/3 runs, 1 solved, 0:0"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("suite: 3/3 runs, 3 solved, 0:0"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("ETA"), std::string::npos);
  EXPECT_EQ(result.err.find('\r'), std::string::npos);
  auto quiet = run_suite(dir.path, {"--suite", suite.string(), "--out",
                                    (dir.path / "quiet").string(), "--no-progress"});
  ASSERT_EQ(quiet.exit_code, 0) << quiet.err;
  EXPECT_EQ(quiet.err.find("ETA"), std::string::npos) << quiet.err;
}

TEST(SuiteRun, SuiteFileErrorsNameTheLine) {
  TempDir dir("badfile");
  auto suite = write_suite(dir.path, "time-limit 10\nconfig nosuch\n");
  auto result = run_suite(dir.path, {"--suite", suite.string(), "--out", (dir.path / "out").string()});
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.err.find("test.suite:3: unknown configuration nosuch"), std::string::npos)
      << result.err;
  auto usage = run_suite(dir.path, {"--out", (dir.path / "out").string()});
  EXPECT_EQ(usage.exit_code, 2);
  EXPECT_NE(usage.err.find("--suite FILE or --domains"), std::string::npos);
}

TEST(SuiteList, PairsProblemsWithTheirDomainFilesAsInTheIpcCopy) {
  TempDir dir("list");
  const fs::path ipc = fs::path(LOOKAHEAD_SOURCE_DIR) / "benchmarks" / "ipc";
  auto result = run_command({suite_binary().string(), "list", "--domains",
                             (ipc / "psr-small").string(), (ipc / "blocks").string(),
                             "--problems-per-domain", "3"},
                            dir.path);
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("psr-small\tp01-s2-n1-l2-f50.pddl\tp01-domain.pddl\t1\t"),
            std::string::npos)
      << result.out;
  EXPECT_NE(result.out.find("psr-small\tp03-s7-n1-l3-f70.pddl\tp03-domain.pddl\t3\t"),
            std::string::npos);
  // Natural order: the three smallest blocks problems, not probBLOCKS-10-*.
  EXPECT_NE(result.out.find("blocks\tprobBLOCKS-4-2.pddl\tdomain.pddl\t4\t4\n"),
            std::string::npos);
  EXPECT_EQ(result.out.find("probBLOCKS-10"), std::string::npos);
  // domain_pNN.pddl beside pNN.pddl (Fast Downward's benchmark convention).
  fs::create_directories(dir.path / "per-problem");
  fs::copy_file(fixtures() / "line" / "domain.pddl", dir.path / "per-problem" / "domain_p07.pddl");
  fs::copy_file(fixtures() / "line" / "p01.pddl", dir.path / "per-problem" / "p07.pddl");
  // A domain file by its content, whatever its name, is not a problem.
  fs::copy_file(fixtures() / "line" / "domain.pddl",
                dir.path / "per-problem" / "domain-variant.pddl");
  auto own = run_command({suite_binary().string(), "list", "--domains",
                          (dir.path / "per-problem").string()},
                         dir.path);
  ASSERT_EQ(own.exit_code, 0) << own.err;
  EXPECT_EQ(own.out, "per-problem\tp07.pddl\tdomain_p07.pddl\t7\t2\n");
}

}  // namespace
}  // namespace suite_test
