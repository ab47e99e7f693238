// The sections of report.md, one function each, in the order they appear.
#pragma once

#include <ostream>
#include <vector>

#include "report.hpp"
#include "report_index.hpp"
#include "report_scores.hpp"

namespace lookahead::suite {

constexpr double kTimeFloor = 0.001;  // seconds: ratios and log axes need positive times

struct ReportContext {
  const std::vector<RunRecord>& records;
  const ReportIndex& index;
  const ReportOptions& options;
  const ReferenceCosts& reference;
};

void write_header(std::ostream& md, const ReportContext& c);
void write_invalid_plans(std::ostream& md, const ReportContext& c);
void write_coverage(std::ostream& md, const ReportContext& c);
void write_outcomes(std::ostream& md, const ReportContext& c);
void write_scores(std::ostream& md, const ReportContext& c);
void write_common_means(std::ostream& md, const ReportContext& c);
void write_comparison(std::ostream& md, const ReportContext& c);
void write_reference_check(std::ostream& md, const ReportContext& c);
void write_plot_list(std::ostream& md, const ReportContext& c, const ReportFiles& files);
void write_per_problem(std::ostream& md, const ReportContext& c);

// The two configurations to compare: the options' or the first two. Throws
// std::runtime_error for a configuration without results.
std::pair<std::string, std::string> compared_pair(const ReportContext& c);

}  // namespace lookahead::suite
