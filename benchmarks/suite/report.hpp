// `suite report DIR`: Markdown tables and gnuplot PNGs from DIR/results.jsonl.
//
// report.md holds the configurations, invalid plans first, coverage per domain with the best
// configuration in bold, IPC scores (quality and agile) per domain and in total, geometric
// means over the problems every configuration solved, the ratios of two configurations,
// costs against a reference, and the per-problem results. Plots (DIR/plots/*.png): the
// cactus plot (problems solved within a time, log time axis up to the limit), log-log
// scatter plots of two configurations (time, expansions, cost; failures on the border, one
// colour per domain), and per domain runtime and plan length against a size read from the
// problem (objects, or ground operators), one line per configuration. A plot that cannot be
// drawn is listed with the reason, never left out silently.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "results.hpp"

namespace lookahead::suite {

enum class SizeAxis { objects, operators, name };
std::optional<SizeAxis> parse_size_axis_text(const std::string& text);
// As above; throws std::invalid_argument naming the choices.
SizeAxis parse_size_axis(const std::string& text);

struct ReportOptions {
  std::filesystem::path dir;
  std::optional<std::string> compare_a;  // default: the first configuration in the results
  std::optional<std::string> compare_b;  // default: the second
  std::filesystem::path gnuplot;         // empty: look up `gnuplot` on PATH
  bool plots = true;
  SizeAxis size_axis = SizeAxis::objects;
  // CSV lines `domain,problem,cost[,...]` ('#' comments), e.g. benchmarks/ipc/optimal-costs.csv:
  // solved costs are checked against them, and they are the best known costs of the scores.
  std::filesystem::path reference_costs;
  std::string title = "Benchmark report";
};

struct ReportFiles {
  std::filesystem::path markdown;
  std::vector<std::filesystem::path> plots;
  std::vector<std::string> plots_not_drawn;  // plots not drawn, or drawn otherwise, and why
};

// Throws std::runtime_error with the cause (no results, gnuplot missing or failing, unknown
// configuration to compare); SuiteIoError when report.md cannot be written.
ReportFiles write_report(const ReportOptions& options);

// The Markdown text alone, for the given records and drawn plots.
std::string render_markdown(const std::vector<RunRecord>& records, const ReportOptions& options,
                            const ReportFiles& files);

// Looks a program up on PATH; nullopt when absent.
std::optional<std::filesystem::path> find_in_path(const std::string& program);

}  // namespace lookahead::suite
