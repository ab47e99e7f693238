// The `planner` program run as a subprocess: exit codes, rendered errors, plan files, the
// statistics JSON, limits, the check summary and the embedded default task.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace {

namespace fs = std::filesystem;
const fs::path kRoot = LOOKAHEAD_SOURCE_DIR;
const fs::path kPlanner = fs::path(LOOKAHEAD_BIN_DIR) / "planner";

struct Outcome {
  int code = -1;
  std::string out, err;
  double seconds = 0;
};

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("lookahead-cli-" + std::to_string(getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Runs `planner <arguments>` in the temporary directory (stdout to `stdout_path`, by default
  // a file that run.out then holds).
  Outcome planner(const std::string& arguments, const std::string& stdout_path = "") {
    const auto start = std::chrono::steady_clock::now();
    const std::string out = stdout_path.empty() ? (dir_ / "out").string() : stdout_path;
    const std::string command = "cd '" + dir_.string() + "' && timeout 60 '" + kPlanner.string() +
                                "' " + arguments + " >'" + out + "' 2>'" +
                                (dir_ / "err").string() + "'";
    const int status = std::system(command.c_str());
    Outcome run;
    run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    run.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    run.out = stdout_path.empty() ? read(dir_ / "out") : "";
    run.err = read(dir_ / "err");
    return run;
  }
  static std::string read(const fs::path& path) {
    std::ifstream in(path);
    std::stringstream buffer;
    buffer << in.rdbuf();
    return buffer.str();
  }
  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  static std::string pddl(const std::string& relative) {
    return "'" + (kRoot / "pddl" / relative).string() + "'";
  }
  static std::string ipc(const std::string& relative) {
    return "'" + (kRoot / "benchmarks/ipc" / relative).string() + "'";
  }
  nlohmann::json stats() { return nlohmann::json::parse(read(dir_ / "stats.json")); }

  fs::path dir_;
};

TEST_F(Cli, CheckPrintsASummary) {
  const Outcome run = planner("check " + pddl("boxes-doors/domain.pddl") + " " +
                          pddl("boxes-doors/simple.pddl"));
  EXPECT_EQ(run.code, 0) << run.err;
  EXPECT_EQ(run.out.rfind("ok: domain boxes-doors (", 0), 0u) << run.out;
  EXPECT_NE(run.out.find("predicates"), std::string::npos);
  EXPECT_NE(run.out.find("actions"), std::string::npos);
  EXPECT_NE(run.out.find("8 objects, 18 init atoms"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("init atoms"), std::string::npos);
  EXPECT_EQ(std::count(run.out.begin(), run.out.end(), '\n'), 1);
  const Outcome domain_only = planner("check " + pddl("boxes-doors/domain.pddl"));
  EXPECT_EQ(domain_only.code, 0);
}

TEST_F(Cli, InputErrorsAreRenderedWithFastDownwardExitCodes) {
  const auto truncated = write("truncated.pddl", "(define (domain d)\n  (:predicates (p ?x)\n");
  Outcome run = planner("check " + truncated.string());
  EXPECT_EQ(run.code, 31) << run.err;
  EXPECT_NE(run.err.find(truncated.string() + ":"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find(": error: "), std::string::npos);

  const auto undefined = write("undefined.pddl",
                               "(define (domain d)\n  (:predicates (p ?x))\n  (:action a\n"
                               "    :parameters (?x)\n    :precondition (q ?x)\n"
                               "    :effect (p ?x)))\n");
  run = planner("check " + undefined.string());
  EXPECT_EQ(run.code, 31) << run.err;
  EXPECT_NE(run.err.find(undefined.string() + ":5:"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("^"), std::string::npos) << run.err;  // the caret line

  // An effect condition with 2^8 disjuncts (preconditions and goals like it become derived
  // predicates; effect conditions do not).
  const auto adl = write("adl.pddl",
                         "(define (domain d)\n  (:requirements :adl)\n"
                         "  (:constants c1 c2 c3 c4 c5 c6 c7) (:predicates (p ?x) (q ?x))\n"
                         "  (:action a\n    :parameters (?x)\n"
                         "    :effect (when (forall (?y) (or (p ?y) (q ?y))) (p ?x))))\n");
  const auto adl_problem = write("adl-problem.pddl",
                                 "(define (problem p) (:domain d) (:objects o)\n"
                                 "  (:init (q o)) (:goal (p o)))\n");
  run = planner("solve " + adl.string() + " " + adl_problem.string() + " --stats-json stats.json");
  EXPECT_EQ(run.code, 34) << run.err;
  EXPECT_NE(run.err.find(adl.string() + ":6:"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("not supported: disjunction too large"), std::string::npos) << run.err;
  EXPECT_EQ(stats()["exit_code"], 34);
  EXPECT_EQ(stats()["error_kind"], "unsupported");

  run = planner("solve " + (dir_ / "missing.pddl").string() + " " + adl_problem.string() +
                " --stats-json stats.json");
  EXPECT_EQ(run.code, 31) << run.err;
  EXPECT_NE(run.err.find("cannot read file"), std::string::npos);
  EXPECT_EQ(stats()["error_kind"], "unreadable");

  run = planner("check " + undefined.string() + " --no-such-option");
  EXPECT_EQ(run.code, 2);
  run = planner("solve --no-such-option --stats-json stats.json");
  EXPECT_EQ(run.code, 2);
  run = planner("solve " + pddl("fruits/domain.pddl") + " " + pddl("fruits/problem.pddl") +
                " --search dfs");
  EXPECT_EQ(run.code, 2);
  run = planner("check");
  EXPECT_EQ(run.code, 2);
  run = planner("frobnicate");
  EXPECT_EQ(run.code, 2);
}

TEST_F(Cli, ConstructsWithoutAGrammarRuleAreUnsupportedNotSyntaxErrors) {
  // Durative actions and numeric comparisons are valid PDDL the grammar has no rule for:
  // exit 34 ("not supported"), not 31, from check and from solve.
  const auto problem = write("problem.pddl",
                             "(define (problem p) (:domain d) (:objects o)\n"
                             "  (:init (q o)) (:goal (p o)))\n");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"(:durative-action a :parameters (?x) :duration (= ?duration 1)\n"
       "    :condition (at start (q ?x)) :effect (at end (p ?x)))",
       "not supported: durative actions (:durative-action)"},
      {"(:action a :parameters (?x) :precondition (and (q ?x) (< (total-cost) 3))\n"
       "    :effect (p ?x))",
       "not supported: numeric comparison '<'"},
  };
  for (const auto& [section, message] : cases) {
    SCOPED_TRACE(message);
    const auto domain = write("domain.pddl",
                              "(define (domain d)\n  (:requirements :adl :action-costs)\n"
                              "  (:predicates (p ?x) (q ?x))\n  (:functions (total-cost))\n  " +
                                  section + ")\n");
    Outcome run = planner("check " + domain.string());
    EXPECT_EQ(run.code, 34) << run.err;
    EXPECT_NE(run.err.find(domain.string() + ":5:"), std::string::npos) << run.err;
    EXPECT_NE(run.err.find(message), std::string::npos) << run.err;
    run = planner("solve " + domain.string() + " " + problem.string() + " --stats-json stats.json");
    EXPECT_EQ(run.code, 34) << run.err;
    EXPECT_EQ(stats()["status"], "unsupported");
  }
}

TEST_F(Cli, DerivedPredicatesSolveAndACycleThroughNegationIsAnInputError) {
  const auto problem = write("problem.pddl",
                             "(define (problem p) (:domain d) (:objects o)\n"
                             "  (:init (q o)) (:goal (r o)))\n");
  const std::string head =
      "(define (domain d)\n  (:requirements :adl :derived-predicates)\n"
      "  (:predicates (p ?x) (q ?x) (r ?x) (done ?x))\n"
      "  (:action a :parameters (?x) :precondition (q ?x) :effect (done ?x))\n";
  const auto good = write("good.pddl", head +
                                           "  (:derived (p ?x) (and (q ?x) (not (done ?x))))\n"
                                           "  (:derived (r ?x) (and (q ?x) (not (p ?x)))))\n");
  Outcome run = planner("solve " + good.string() + " " + problem.string() + " --plan-file plan");
  EXPECT_EQ(run.code, 0) << run.err;
  run = planner("validate " + good.string() + " " + problem.string() + " plan");
  EXPECT_EQ(run.code, 0) << run.out << run.err;
  // p needs (not r), r needs (not p): no stratification; exit 31 from check and from solve.
  const auto cyclic = write("cyclic.pddl", head +
                                               "  (:derived (p ?x) (and (q ?x) (not (r ?x))))\n"
                                               "  (:derived (r ?x) (and (q ?x) (not (p ?x)))))\n");
  for (const std::string& command :
       {"check " + cyclic.string(), "solve " + cyclic.string() + " " + problem.string()}) {
    run = planner(command);
    EXPECT_EQ(run.code, 31) << run.err;
    EXPECT_NE(run.err.find(cyclic.string() + ":5:3:"), std::string::npos) << run.err;
    EXPECT_NE(run.err.find("'p', 'r'"), std::string::npos) << run.err;
    EXPECT_NE(run.err.find("cannot be stratified"), std::string::npos) << run.err;
  }
}

TEST_F(Cli, MalformedInputsFailFastWithALocatedMessage) {
  const std::string domain_text = read(kRoot / "pddl/ipc-extra/zenotravel/domain.pddl");
  const std::string problem_text = read(kRoot / "pddl/ipc-extra/zenotravel/p01.pddl");
  auto replaced = [](std::string text, const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? text : text.replace(at, from.size(), to);
  };
  struct Bad {
    const char* name;
    bool in_domain;
    std::string text;
    int code;
    const char* fragment;
  };
  std::string junk;
  for (int i = 0; i < 512; ++i) junk += static_cast<char>(i * 37 % 256);
  const std::vector<Bad> cases = {
      {"truncated domain", true, domain_text.substr(0, domain_text.size() / 2), 31, "not closed"},
      {"extra parenthesis", true, domain_text + ")", 31, "unbalanced ')'"},
      {"empty domain", true, "", 31, "empty file"},
      {"binary junk", true, junk, 31, "binary data"},
      {"undeclared type", true, replaced(domain_text, "?p - person ?a", "?p - persn ?a"), 31,
       "undefined type 'persn'"},
      {"undeclared predicate", true, replaced(domain_text, "(in ?p ?a)))", "(inside ?p ?a)))"), 31,
       "undefined predicate 'inside'"},
      {"wrong arity", true,
       replaced(domain_text, "(and (at ?p ?c) (at ?a ?c))", "(and (at ?p) (at ?a ?c))"), 31,
       "takes 2 arguments, 1 given"},
      {"duplicate action", true, replaced(domain_text, "(:action debark", "(:action board"), 31,
       "duplicate action 'board'"},
      {"problem of another domain", false,
       replaced(problem_text, "(:domain zeno-travel)", "(:domain logistics)"), 31,
       "is for domain 'logistics'"},
      {"undeclared object", false,
       replaced(problem_text, "(:goal (and", "(:goal (and (at person1 paris)"), 31,
       "undefined object or constant 'paris'"},
      {"truncated problem", false, problem_text.substr(0, problem_text.size() / 2), 31,
       "not closed"},
      {"domain given as problem", false, domain_text, 31, "expected 'problem'"},
  };
  for (const Bad& bad : cases) {
    SCOPED_TRACE(bad.name);
    const auto file = write("bad.pddl", bad.text);
    const std::string domain =
        bad.in_domain ? file.string() : (kRoot / "pddl/ipc-extra/zenotravel/domain.pddl").string();
    const std::string problem =
        bad.in_domain ? (kRoot / "pddl/ipc-extra/zenotravel/p01.pddl").string() : file.string();
    const Outcome run = planner("solve '" + domain + "' '" + problem + "' --time-limit 5");
    EXPECT_EQ(run.code, bad.code) << run.err;
    EXPECT_EQ(run.err.rfind(file.string() + ":", 0), 0u) << run.err;  // file:line:column
    EXPECT_NE(run.err.find(": error: "), std::string::npos) << run.err;
    EXPECT_NE(run.err.find(bad.fragment), std::string::npos) << run.err;
    EXPECT_LT(run.seconds, 5.0);
  }
}

TEST_F(Cli, HelpDocumentsTheExitCodes) {
  const Outcome run = planner("--help");
  EXPECT_EQ(run.code, 0);
  for (const char* code : {"   0 ", "   1 ", "   2 ", "  10 ", "  11 ", "  12 ", "  22 ", "  23 ",
                           "  24 ", "  30 ", "  31 ", "  32 ", "  34 "}) {
    EXPECT_NE(run.out.find(code), std::string::npos) << code;
  }
  EXPECT_NE(planner("solve --help").out.find("--time-limit"), std::string::npos);
}

TEST_F(Cli, SolveWritesPlanFileAndStats) {
  const Outcome run = planner("solve " + pddl("boxes-doors/domain.pddl") + " " +
                          pddl("boxes-doors/simple.pddl") +
                          " --plan-file plan.txt --stats-json stats.json --quiet");
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_TRUE(run.err.empty()) << run.err;  // --quiet
  const std::string plan = read(dir_ / "plan.txt");
  EXPECT_EQ(plan, run.out);
  std::istringstream lines(plan);
  std::string line;
  std::size_t steps = 0;
  std::string last;
  while (std::getline(lines, line)) {
    if (line.rfind(";", 0) == 0) {
      last = line;
      continue;
    }
    EXPECT_EQ(line.front(), '(');
    EXPECT_EQ(line.back(), ')');
    ++steps;
  }
  EXPECT_EQ(last, "; cost = " + std::to_string(steps) + " (unit cost)");
  const auto json = stats();
  for (const char* key :
       {"status", "exit_code", "plan_length", "plan_cost", "expanded", "generated", "evaluated",
        "landmarks", "landmark_orderings", "facts", "operators", "time", "peak_memory_kb"}) {
    EXPECT_TRUE(json.contains(key)) << key;
  }
  for (const char* key : {"parse", "ground", "search", "landmarks", "total"}) {
    EXPECT_TRUE(json["time"].contains(key)) << key;
  }
  EXPECT_EQ(json["status"], "solved");
  // The default search is lama-first: it built a landmark graph, within the search time.
  EXPECT_GT(json["landmarks"].get<int>(), 0);
  EXPECT_LE(json["time"]["landmarks"].get<double>(), json["time"]["search"].get<double>());
  EXPECT_EQ(json["exit_code"], 0);
  EXPECT_EQ(json["plan_length"], steps);
  EXPECT_GT(json["expanded"].get<int>(), 0);
  EXPECT_GT(json["peak_memory_kb"].get<int>(), 0);
  EXPECT_GE(json["time"]["total"].get<double>(), json["time"]["ground"].get<double>());

  // The plan validates; a broken one names its step; a garbled one is a syntax error.
  EXPECT_EQ(planner("validate " + pddl("boxes-doors/domain.pddl") + " " +
                    pddl("boxes-doors/simple.pddl") + " plan.txt")
                .code,
            0);
  write("bad.txt", "(move l1 l3)\n");
  const Outcome bad = planner("validate " + pddl("boxes-doors/domain.pddl") + " " +
                          pddl("boxes-doors/simple.pddl") + " bad.txt");
  EXPECT_EQ(bad.code, 1);
  EXPECT_NE(bad.out.find("step 1 (move l1 l3): precondition"), std::string::npos) << bad.out;
  write("short.txt", "");
  const Outcome unmet = planner("validate " + pddl("boxes-doors/domain.pddl") + " " +
                            pddl("boxes-doors/simple.pddl") + " short.txt");
  EXPECT_EQ(unmet.code, 1);
  EXPECT_NE(unmet.out.find("(box-at b2 l4)"), std::string::npos) << unmet.out;
  write("garbled.txt", "(move l1 l2\n");
  EXPECT_EQ(planner("validate " + pddl("boxes-doors/domain.pddl") + " " +
                    pddl("boxes-doors/simple.pddl") + " garbled.txt")
                .code,
            31);
}

TEST_F(Cli, OptimalWithActionCosts) {
  const Outcome run = planner("solve " + ipc("elevators-opt08-strips/domain.pddl") + " " +
                          ipc("elevators-opt08-strips/p01.pddl") + " --optimal -q --plan-file p.txt");
  ASSERT_EQ(run.code, 0) << run.err;
  // 42 is the optimum listed in benchmarks/ipc/optimal-costs.csv.
  EXPECT_NE(run.out.find("; cost = 42 (general cost)"), std::string::npos) << run.out;
  EXPECT_EQ(planner("validate " + ipc("elevators-opt08-strips/domain.pddl") + " " +
                    ipc("elevators-opt08-strips/p01.pddl") + " p.txt")
                .code,
            0);
}

TEST_F(Cli, UnsolvableAndExhausted) {
  Outcome run = planner("solve " + pddl("unsolvable/islands-domain.pddl") + " " +
                    pddl("unsolvable/islands.pddl") + " --stats-json stats.json");
  EXPECT_EQ(run.code, 10) << run.err;  // proved by grounding, as FD's translator
  EXPECT_TRUE(run.out.empty());
  EXPECT_EQ(stats()["expanded"], 0);
  EXPECT_EQ(stats()["status"], "unsolvable");

  run = planner("solve " + pddl("unsolvable/islands-domain.pddl") + " " +
                pddl("unsolvable/one-way.pddl") +
                " --search astar --heuristic blind --stats-json stats.json");
  EXPECT_EQ(run.code, 11) << run.err;
  EXPECT_GT(stats()["expanded"].get<int>(), 0);

  run = planner("solve " + pddl("unsolvable/pigeons-domain.pddl") + " " +
                pddl("unsolvable/pigeons-5-4.pddl") + " -q");
  EXPECT_EQ(run.code, 11) << run.err;

  run = planner("solve " + pddl("unsolvable/pigeons-domain.pddl") + " " +
                pddl("unsolvable/pigeons-3-2.pddl") + " --search ehc -q");
  EXPECT_EQ(run.code, 12) << run.err;
}

TEST_F(Cli, TimeLimitEndsTheRunCleanly) {
  // Blind breadth-first search on a large task: stopped by the search or the watchdog.
  Outcome run = planner("solve " + ipc("blocks/domain.pddl") + " " + ipc("blocks/probBLOCKS-17-0.pddl") +
                    " --search bfs --heuristic blind --time-limit 1 --stats-json stats.json -q");
  EXPECT_EQ(run.code, 23) << run.err;
  EXPECT_LT(run.seconds, 15.0);  // generous: CI runs suites in parallel on 2 cores
  EXPECT_EQ(stats()["status"], "out-of-time");
  EXPECT_EQ(stats()["exit_code"], 23);
  // A limit shorter than grounding the largest satellite task: the watchdog ends it.
  run = planner("solve " + ipc("satellite/domain.pddl") + " " + ipc("satellite/p33-HC-pfile13.pddl") +
                " --time-limit 0.05 --stats-json stats.json -q");
  EXPECT_EQ(run.code, 23) << run.err;
  EXPECT_LT(run.seconds, 15.0);
  EXPECT_EQ(stats()["exit_code"], 23);
}

TEST_F(Cli, MemoryLimitEndsTheRunCleanly) {
  const Outcome run = planner("solve " + ipc("gripper/domain.pddl") + " " + ipc("gripper/prob20.pddl") +
                          " --search bfs --heuristic blind --memory-limit 60 --time-limit 60"
                          " --stats-json stats.json -q");
  EXPECT_EQ(run.code, 22) << run.err;
  EXPECT_EQ(stats()["status"], "out-of-memory");
  EXPECT_EQ(stats()["exit_code"], 22);
}

TEST_F(Cli, EmbeddedDefaultTaskFromAnyDirectory) {
  const Outcome run = planner("solve --plan-file plan.txt");
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_NE(run.out.find("; cost = "), std::string::npos);
  // The plan is valid for the fruit-stacking files it was compiled from.
  EXPECT_EQ(planner("validate " + pddl("fruit-stacking/domain.pddl") + " " +
                    pddl("fruit-stacking/problem.pddl") + " plan.txt")
                .code,
            0);
}

TEST_F(Cli, InputFilesThatAreNotRegularFilesAreUnreadable) {
  // Devices never hang the planner, directories are not empty files or empty plans.
  const std::string domain = pddl("boxes-doors/domain.pddl");
  const std::string problem = pddl("boxes-doors/simple.pddl");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"check /dev/zero", "/dev/zero: error: cannot read file: not a regular file"},
      {"validate " + domain + " " + problem + " /dev/zero",
       "/dev/zero: error: cannot read file: not a regular file"},
      {"validate " + domain + " " + problem + " '" + dir_.string() + "'",
       dir_.string() + ": error: cannot read file: not a regular file (a directory)"},
      {"check '" + dir_.string() + "'",
       dir_.string() + ": error: cannot read file: not a regular file (a directory)"},
  };
  for (const auto& [arguments, message] : cases) {
    SCOPED_TRACE(arguments);
    const Outcome run = planner(arguments);
    EXPECT_EQ(run.code, 31) << run.err;
    EXPECT_NE(run.err.find(message), std::string::npos) << run.err;
    EXPECT_EQ(run.out.find("valid plan"), std::string::npos) << run.out;
    EXPECT_LT(run.seconds, 10.0);
  }
}

TEST_F(Cli, OutputThatCannotBeWrittenIsAnError) {
  const std::string solve =
      "solve " + pddl("boxes-doors/domain.pddl") + " " + pddl("boxes-doors/simple.pddl") + " -q";
  Outcome run = planner(solve + " --plan-file /dev/full");
  EXPECT_EQ(run.code, 30) << run.err;
  EXPECT_NE(run.err.find("/dev/full"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("a plan was found (11 steps, cost 11) but could not be written"),
            std::string::npos)
      << run.err;
  run = planner(solve + " --plan-file /no/such/dir/plan");
  EXPECT_EQ(run.code, 30) << run.err;
  EXPECT_NE(run.err.find("/no/such/dir/plan"), std::string::npos) << run.err;
  run = planner(solve + " --stats-json /dev/full");
  EXPECT_EQ(run.code, 30) << run.err;
  EXPECT_NE(run.err.find("cannot write the statistics"), std::string::npos) << run.err;
  run = planner(solve + " --plan-file plan.txt", "/dev/full");
  EXPECT_EQ(run.code, 30) << run.err;
  EXPECT_NE(run.err.find("standard output"), std::string::npos) << run.err;
  run = planner("check " + pddl("boxes-doors/domain.pddl"), "/dev/full");
  EXPECT_EQ(run.code, 30) << run.err;
  // The same runs with working outputs succeed.
  EXPECT_EQ(planner(solve + " --plan-file plan.txt --stats-json stats.json").code, 0);
}

TEST_F(Cli, OptionValuesOutOfRangeAreUsageErrorsNamingTheOption) {
  const std::string solve =
      "solve " + pddl("boxes-doors/domain.pddl") + " " + pddl("boxes-doors/simple.pddl") + " -q";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--time-limit 1e300", "--time-limit"},
      {"--time-limit inf", "--time-limit"},
      {"--time-limit -1", "--time-limit"},
      {"--memory-limit -5", "--memory-limit"},
      {"--memory-limit 17592186044416", "--memory-limit"},
      {"--memory-limit 100T", "--memory-limit"},
      {"--search wastar --weight inf", "--weight"},
      {"--search wastar --weight 0.5", "--weight"},
      {"--seed -1", "--seed"},
  };
  for (const auto& [options, name] : cases) {
    SCOPED_TRACE(options);
    const Outcome run = planner(solve + " " + options + " --stats-json stats.json");
    EXPECT_EQ(run.code, 2) << run.err;
    EXPECT_NE(run.err.find(name), std::string::npos) << run.err;
    EXPECT_EQ(run.err.find("internal error"), std::string::npos) << run.err;
    EXPECT_EQ(stats()["error_kind"], "usage");
  }
}

TEST_F(Cli, FollowsFastDownwardConventions) {
  const std::string domain = pddl("boxes-doors/domain.pddl");
  const std::string problem = pddl("boxes-doors/simple.pddl");
  // The plan goes to ./sas_plan by default, and only to stdout with --plan-file -.
  Outcome run = planner("solve " + domain + " " + problem + " -q");
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_EQ(read(dir_ / "sas_plan"), run.out);
  fs::remove(dir_ / "sas_plan");
  run = planner("solve " + domain + " " + problem + " -q --plan-file -");
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_FALSE(fs::exists(dir_ / "sas_plan"));
  EXPECT_NE(run.out.find("; cost = 11"), std::string::npos);
  // Limits with FD's units.
  run = planner("solve " + domain + " " + problem + " -q --time-limit 5m --memory-limit 2G");
  EXPECT_EQ(run.code, 0) << run.err;
  run = planner("solve " + domain + " " + problem + " -q --time-limit 30s --memory-limit 512M");
  EXPECT_EQ(run.code, 0) << run.err;
  // --version names the program and the project version.
  run = planner("--version");
  EXPECT_EQ(run.code, 0);
  EXPECT_EQ(run.out.rfind("planner (Lookahead) ", 0), 0u) << run.out;
  // A* alone is admissible: LM-cut, and the optimal cost of elevators p01 (42).
  run = planner("solve " + ipc("elevators-opt08-strips/domain.pddl") + " " +
                ipc("elevators-opt08-strips/p01.pddl") + " --search astar --plan-file -");
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_NE(run.err.find("search: astar + lmcut"), std::string::npos) << run.err;
  EXPECT_NE(run.out.find("; cost = 42 (general cost)"), std::string::npos) << run.out;
}

// --alias lama is anytime, as Fast Downward's: each better plan goes to sas_plan.1, .2, ...
// when it is found (stale numbered files of an earlier run removed first), none to sas_plan.
TEST_F(Cli, AnytimeAliasWritesNumberedPlanFilesOfFallingCost) {
  const std::string domain = ipc("elevators-opt08-strips/domain.pddl");
  const std::string problem = ipc("elevators-opt08-strips/p01.pddl");
  for (int n = 1; n <= 9; ++n) write("sas_plan." + std::to_string(n), "(stale)\n");
  const Outcome run = planner("solve " + domain + " " + problem +
                              " --alias lama --time-limit 20 --stats-json stats.json");
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_FALSE(fs::exists(dir_ / "sas_plan"));
  // --stats-json lists the same plans, in the order found, with the time each took.
  const nlohmann::json plans = stats()["plans"];
  long previous_cost = -1;
  int files = 0;
  for (; fs::exists(dir_ / ("sas_plan." + std::to_string(files + 1))); ++files) {
    const std::string name = "sas_plan." + std::to_string(files + 1);
    EXPECT_EQ(planner("validate " + domain + " " + problem + " " + name).code, 0) << name;
    const std::string text = read(dir_ / name);
    const auto at = text.find("; cost = ");
    ASSERT_NE(at, std::string::npos) << text;
    const long cost = std::stol(text.substr(at + 9));
    if (previous_cost >= 0) {
      EXPECT_LT(cost, previous_cost) << name;
    }
    previous_cost = cost;
    ASSERT_LT(std::size_t(files), plans.size()) << plans.dump();
    EXPECT_EQ(plans[std::size_t(files)]["cost"].get<long>(), cost) << plans.dump();
    EXPECT_EQ(plans[std::size_t(files)]["file"].get<std::string>(), name) << plans.dump();
    if (files > 0) {
      EXPECT_GE(plans[std::size_t(files)]["seconds"].get<double>(),
                plans[std::size_t(files) - 1]["seconds"].get<double>());
    }
  }
  ASSERT_GE(files, 1) << run.err;
  EXPECT_EQ(plans.size(), std::size_t(files)) << plans.dump();
  EXPECT_LT(files, 9);  // the stale files are gone, not renumbered
  EXPECT_EQ(read(dir_ / ("sas_plan." + std::to_string(files))), run.out);  // the best one

  // An alias chooses the search: combined with an option that does, it is a usage error.
  EXPECT_EQ(planner("solve " + domain + " " + problem + " --alias lama --search astar").code, 2);
  const Outcome unknown = planner("solve " + domain + " " + problem + " --alias lama-2011");
  EXPECT_EQ(unknown.code, 2);
  EXPECT_NE(unknown.err.find("unknown alias 'lama-2011' (lama-first | lama)"), std::string::npos)
      << unknown.err;
}

// A disjunctive goal is reached by a goal operator that is no step of a plan: the numbered
// plans of an anytime run leave it out too, and count their steps without it.
TEST_F(Cli, AnytimePlansOfADisjunctiveGoalHaveOnlyRealSteps) {
  const std::string domain = pddl("adl/keys-doors/domain.pddl");
  const std::string problem = pddl("adl/keys-doors/p02.pddl");
  const Outcome run = planner("solve " + domain + " " + problem +
                              " --alias lama --time-limit 5 --stats-json stats.json");
  ASSERT_EQ(run.code, 0) << run.err;
  const nlohmann::json plans = stats()["plans"];
  ASSERT_GE(plans.size(), 1u) << plans.dump();
  for (std::size_t i = 0; i < plans.size(); ++i) {
    const std::string name = "sas_plan." + std::to_string(i + 1);
    EXPECT_EQ(planner("validate " + domain + " " + problem + " " + name).code, 0) << name;
    const std::string text = read(dir_ / name);
    EXPECT_EQ(text.find("__goal"), std::string::npos) << text;
    long steps = text.rfind('(', 0) == 0 ? 1 : 0;  // lines that begin with "("
    for (std::size_t at = text.find("\n("); at != std::string::npos; at = text.find("\n(", at + 1))
      ++steps;
    EXPECT_EQ(plans[i]["length"].get<long>(), steps) << plans.dump();
  }
}

TEST_F(Cli, ALoneProblemFindsItsDomainByFastDownwardsRules) {
  const std::string domain_text = read(kRoot / "pddl/boxes-doors/domain.pddl");
  const std::string problem_text = read(kRoot / "pddl/boxes-doors/simple.pddl");
  // (domain file, problem file) pairs, each in a directory of its own.
  const std::vector<std::pair<std::string, std::string>> layouts = {
      {"domain.pddl", "task.pddl"},          {"p01-domain.pddl", "p01-a.pddl"},
      {"p07-domain.pddl", "p07.pddl"},       {"domain_p12.pddl", "p12.pddl"},
      {"boxes-domain.pddl", "boxes-problem.pddl"},
  };
  for (const auto& [domain_name, problem_name] : layouts) {
    SCOPED_TRACE(problem_name);
    const fs::path layout = dir_ / ("layout-" + problem_name);
    fs::create_directories(layout);
    std::ofstream(layout / domain_name) << domain_text;
    std::ofstream(layout / problem_name) << problem_text;
    const Outcome run =
        planner("solve '" + (layout / problem_name).string() + "' -q --plan-file -");
    EXPECT_EQ(run.code, 0) << run.err;
    EXPECT_NE(run.out.find("; cost = 11"), std::string::npos) << run.out;
  }
  // No rule matches: a usage error that lists what was tried.
  const fs::path lonely = dir_ / "lonely";
  fs::create_directories(lonely);
  std::ofstream(lonely / "p1.pddl") << problem_text;
  std::ofstream(lonely / "p01x.pddl") << problem_text;
  std::ofstream(lonely / "domain_p01x.pddl") << domain_text;  // pNN must end the word
  for (const char* name : {"p1.pddl", "p01x.pddl"}) {
    const Outcome run = planner("solve '" + (lonely / name).string() + "' -q");
    EXPECT_EQ(run.code, 2) << run.err;
    EXPECT_NE(run.err.find((lonely / "domain.pddl").string()), std::string::npos) << run.err;
  }
}

TEST_F(Cli, CheckRefusesWhatSolveRefusesWithTheSameError) {
  // An effect condition of 2^8 disjuncts (in a precondition it would become a derived
  // predicate; effect conditions are not made linear yet).
  const auto domain = write("forall.pddl",
                            "(define (domain d)\n  (:requirements :adl)\n"
                            "  (:constants c1 c2 c3 c4 c5 c6 c7) (:predicates (p ?x) (q ?x))\n"
                            "  (:action a\n    :parameters ()\n"
                            "    :effect (when (forall (?x) (or (p ?x) (q ?x))) (p c1))))\n");
  const auto problem = write("problem.pddl",
                             "(define (problem p) (:domain d) (:objects o)\n"
                             "  (:init (q o)) (:goal (p o)))\n");
  const Outcome check = planner("check " + domain.string() + " " + problem.string());
  const Outcome check_domain = planner("check " + domain.string());
  const Outcome solve = planner("solve " + domain.string() + " " + problem.string() + " -q");
  EXPECT_EQ(check.code, 34) << check.err;
  EXPECT_EQ(check_domain.code, 34) << check_domain.err;
  EXPECT_EQ(solve.code, 34) << solve.err;
  EXPECT_NE(solve.err.find(domain.string() + ":6:"), std::string::npos) << solve.err;
  EXPECT_EQ(check.err, solve.err);
  EXPECT_EQ(check_domain.err, solve.err);
}

}  // namespace
