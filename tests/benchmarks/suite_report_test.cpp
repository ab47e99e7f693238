// `suite report DIR`: report.md content and the PNG plots.
#include <gtest/gtest.h>

#include "suite_test_support.hpp"

namespace suite_test {
namespace {

bool is_png(const fs::path& file) {
  std::string head = read_file(file).substr(0, 8);
  return head == std::string("\x89PNG\r\n\x1a\n", 8);
}

TEST(SuiteReport, WritesTablesRatiosAndPlots) {
  TempDir dir("report");
  auto suite = write_suite(dir.path, "config default\nconfig fake-good = command " +
                                         fake("good") + "\nconfig weak = command " +
                                         fake("fail-after:2") + "\nconfig liar = command " +
                                         fake("invalid") + "\n");
  const fs::path out = dir.path / "out";
  auto run = run_suite(dir.path, {"--suite", suite.string(), "--out", out.string()});
  ASSERT_EQ(run.exit_code, 0) << run.err;

  auto report = run_command({suite_binary().string(), "report", out.string(), "--compare",
                             "default", "fake-good"},
                            dir.path);
  ASSERT_EQ(report.exit_code, 0) << report.err;
  const std::string md = read_file(out / "report.md");
  // Coverage per domain x config in the suite's order, with sums.
  EXPECT_NE(md.find("| domain | problems | default | fake-good | weak | liar |"),
            std::string::npos)
      << md;
  // The best configurations of the row in bold.
  EXPECT_NE(md.find("| line | 3 | **3** | **3** | 2 | 0 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| **sum** | **3** | **3** | **3** | 2 | 0 |"), std::string::npos) << md;
  // Outcome counts, loud invalid plans.
  EXPECT_NE(md.find("| weak | 2 | 0 | 0 | 0 | 0 | 1 |"), std::string::npos) << md;
  EXPECT_NE(md.find("## INVALID PLANS (3)"), std::string::npos);
  // The comparison on the three commonly solved problems, costs 1 + 2 + 3 on both sides.
  EXPECT_NE(md.find("## fake-good against default on commonly solved problems"),
            std::string::npos);
  EXPECT_NE(md.find("| **all** | **3** | **"), std::string::npos) << md;
  EXPECT_NE(md.find("** | **6** | **6** |"), std::string::npos) << md;
  // Per-problem rows: time (plan length) or status.
  EXPECT_NE(md.find("| p03.pddl | 3 | 4 |"), std::string::npos);
  EXPECT_NE(md.find("(3) | error | invalid |"), std::string::npos) << md;

  for (const char* png : {"coverage.png", "line-runtime.png", "line-length.png"}) {
    const fs::path file = out / "plots" / png;
    ASSERT_TRUE(fs::exists(file)) << file;
    EXPECT_GT(fs::file_size(file), 1000u) << file;
    EXPECT_TRUE(is_png(file)) << file;
    EXPECT_NE(md.find(std::string("(plots/") + png + ")"), std::string::npos) << png;
  }
  // Default comparison: the first two configurations.
  auto again = run_command({suite_binary().string(), "report", out.string(), "--no-plots"},
                           dir.path);
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(read_file(out / "report.md").find("## fake-good against default"), std::string::npos);

  // Costs checked against a reference: p02's reference is too low, p03's too high.
  write_file(dir.path / "costs.csv", "# domain,problem,cost\nline,p01.pddl,1\nline,p02.pddl,1\n"
                                     "line,p03.pddl,4\nother,p01.pddl,9\n");
  auto checked = run_command({suite_binary().string(), "report", out.string(), "--no-plots",
                              "--reference-costs", (dir.path / "costs.csv").string()},
                             dir.path);
  ASSERT_EQ(checked.exit_code, 0) << checked.err;
  const std::string with_costs = read_file(out / "report.md");
  EXPECT_NE(with_costs.find("## Plan costs against costs.csv"), std::string::npos);
  EXPECT_NE(with_costs.find("| default | 3 | 1 | 1 | 1 |"), std::string::npos) << with_costs;
  EXPECT_NE(with_costs.find("| weak | 2 | 1 | 1 | 0 |"), std::string::npos) << with_costs;
  EXPECT_NE(with_costs.find("- BELOW REFERENCE: fake-good on line/p03.pddl: 3 < 4"),
            std::string::npos)
      << with_costs;

  auto unknown = run_command({suite_binary().string(), "report", out.string(), "--compare",
                              "default", "nosuch"},
                             dir.path);
  EXPECT_EQ(unknown.exit_code, 1);
  EXPECT_NE(unknown.err.find("no results for configuration 'nosuch'"), std::string::npos);
}

// A results file written by hand, limit T = 100 s, so that every score is known in advance:
//   d1/p1: A cost 10 in 0.5 s, B cost 8 in 10 s   quality A 8/10, B 1; agile A 1, B 1 - log 10/log 100
//   d1/p2: A cost 5 in 100 s, B timeout          quality A 1;        agile A 1 - log 100/log 100 = 0
//   d2/p1: A unsolvable, B cost 4 in 1 s         quality B 1;        agile B 1
void write_hand_made_results(const fs::path& out) {
  fs::create_directories(out);
  auto row = [](const char* domain, const char* problem, const char* config, const char* status,
                const std::string& rest) {
    return std::string("{\"domain\":\"") + domain + "\",\"problem\":\"" + problem +
           "\",\"config\":\"" + config + "\",\"status\":\"" + status +
           "\",\"time_limit\":100,\"memory_limit_mb\":1024" + rest + "}\n";
  };
  write_file(out / "results.jsonl",
             row("d1", "p1.pddl", "A", "solved",
                 ",\"cost\":10,\"plan_length\":10,\"wall_time\":0.5,\"expansions\":100,"
                 "\"objects\":4,\"ground_operators\":30") +
                 row("d1", "p1.pddl", "B", "solved",
                     ",\"cost\":8,\"plan_length\":8,\"wall_time\":10,\"expansions\":1000,"
                     "\"objects\":4,\"ground_operators\":30") +
                 row("d1", "p2.pddl", "A", "solved",
                     ",\"cost\":5,\"plan_length\":5,\"wall_time\":100,\"expansions\":50,"
                     "\"objects\":4,\"ground_operators\":12") +
                 row("d1", "p2.pddl", "B", "timeout", ",\"wall_time\":100.5,\"objects\":4") +
                 row("d2", "p1.pddl", "A", "unsolvable", ",\"wall_time\":0.2") +
                 row("d2", "p1.pddl", "B", "solved",
                     ",\"cost\":4,\"plan_length\":4,\"wall_time\":1,\"expansions\":9"));
}

TEST(SuiteReport, ScoresAndPlotsOfAHandMadeResultsFile) {
  TempDir dir("report-scores");
  const fs::path out = dir.path / "out";
  write_hand_made_results(out);
  auto report = run_command({suite_binary().string(), "report", out.string()}, dir.path);
  ASSERT_EQ(report.exit_code, 0) << report.err;
  const std::string md = read_file(out / "report.md");
  // Coverage, the best of each row in bold (a tie: both).
  EXPECT_NE(md.find("| d1 | 2 | **2** | 1 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| d2 | 1 | 0 | **1** |"), std::string::npos) << md;
  EXPECT_NE(md.find("| **sum** | **3** | **2** | **2** |"), std::string::npos) << md;
  // Quality: A 0.8 + 1 in d1; B 1 in d1 and 1 in d2.
  const auto quality = md.find("### quality score");
  const auto agile = md.find("### agile score");
  ASSERT_NE(quality, std::string::npos);
  ASSERT_NE(agile, std::string::npos);
  const std::string quality_table = md.substr(quality, agile - quality);
  EXPECT_NE(quality_table.find("| d1 | **1.80** | 1.00 |"), std::string::npos) << quality_table;
  EXPECT_NE(quality_table.find("| d2 | 0.00 | **1.00** |"), std::string::npos) << quality_table;
  EXPECT_NE(quality_table.find("| **sum** | 1.80 | **2.00** |"), std::string::npos);
  // Agile: A 1 + 0 in d1; B 0.5 in d1 and 1 in d2.
  const std::string agile_table = md.substr(agile, 300);
  EXPECT_NE(agile_table.find("| d1 | **1.00** | 0.50 |"), std::string::npos) << agile_table;
  EXPECT_NE(agile_table.find("| d2 | 0.00 | **1.00** |"), std::string::npos) << agile_table;
  EXPECT_NE(agile_table.find("| **sum** | 1.00 | **1.50** |"), std::string::npos);
  // Geometric means over the one problem both solved (d1/p1).
  EXPECT_NE(md.find("## Geometric means over the 1 problems every configuration solved"),
            std::string::npos);
  EXPECT_NE(md.find("| A | 0.5 | 100 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| B | 10 | 1000 |"), std::string::npos) << md;
  // d1's two problems have the same object count: still plotted; d2 has no object count: said.
  EXPECT_NE(md.find("- Not drawn: d2: no objects known for its problems"), std::string::npos);
  for (const char* png : {"coverage", "scatter-time-A-B", "scatter-expansions-A-B",
                          "scatter-cost-A-B", "d1-runtime", "d1-length"}) {
    const fs::path file = out / "plots" / (std::string(png) + ".png");
    ASSERT_TRUE(fs::exists(file)) << file;
    EXPECT_TRUE(is_png(file)) << file;
  }
  // The cactus plot runs to the time limit on a log axis; scatter plots are log-log with the
  // diagonal, and B's timeout on d1/p2 sits on the border (1.5 x the limit).
  const std::string cactus = read_file(out / "plots" / "coverage.gp");
  EXPECT_NE(cactus.find("set logscale x"), std::string::npos);
  EXPECT_NE(cactus.find("set xrange [0.001:100]"), std::string::npos) << cactus;
  const std::string scatter = read_file(out / "plots" / "scatter-time-A-B.gp");
  EXPECT_NE(scatter.find("set logscale x\nset logscale y"), std::string::npos);
  EXPECT_NE(scatter.find("x with lines"), std::string::npos);
  // Each domain its own colour and mark.
  EXPECT_NE(scatter.find("with points pt 7 ps 1.2 lc rgb \"#1f77b4\" title \"d1\""),
            std::string::npos) << scatter;
  EXPECT_NE(scatter.find("with points pt 5 ps 1.2 lc rgb \"#ff7f0e\" title \"d2\""),
            std::string::npos) << scatter;
  const std::string d1_points = read_file(out / "plots" / "scatter-time-A-B-0.dat");
  EXPECT_NE(d1_points.find("0.5 10\n"), std::string::npos) << d1_points;
  EXPECT_NE(d1_points.find("100 150\n"), std::string::npos) << d1_points;
  const std::string d2_points = read_file(out / "plots" / "scatter-time-A-B-1.dat");
  EXPECT_NE(d2_points.find("150 1\n"), std::string::npos) << d2_points;

  // The best known cost from a reference: d1/p1 costs 6 at best, so A scores 0.6 and B 0.75.
  write_file(dir.path / "best.csv", "d1,p1.pddl,6\n");
  auto with_reference = run_command({suite_binary().string(), "report", out.string(),
                                     "--no-plots", "--reference-costs",
                                     (dir.path / "best.csv").string(), "--size", "operators"},
                                    dir.path);
  ASSERT_EQ(with_reference.exit_code, 0) << with_reference.err;
  const std::string md2 = read_file(out / "report.md");
  EXPECT_NE(md2.find("| d1 | **1.60** | 0.75 |"), std::string::npos) << md2;
}

TEST(SuiteReport, EveryCommandHasHelp) {
  TempDir dir("help");
  for (const char* command : {"run", "report", "collect", "list", "configs", "run-slice"}) {
    auto result = run_command({suite_binary().string(), command, "--help"}, dir.path);
    EXPECT_EQ(result.exit_code, 0) << command << ": " << result.err;
    EXPECT_NE(result.out.find(std::string("usage: suite ") + command), std::string::npos)
        << result.out;
  }
  auto run = run_command({suite_binary().string(), "run", "--help"}, dir.path);
  for (const char* option : {"--backend", "--partition", "--array-limit", "--slurm-option",
                             "--no-wait", "--time-limit"}) {
    EXPECT_NE(run.out.find(option), std::string::npos) << option;
  }
}

TEST(SuiteReport, EmptyResultsFolderIsAnError) {
  TempDir dir("report-empty");
  auto result = run_command({suite_binary().string(), "report", dir.path.string()}, dir.path);
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.err.find("no results"), std::string::npos) << result.err;
}

}  // namespace
}  // namespace suite_test
