// The report's plots, drawn with gnuplot (pngcairo): each plot is a PlotSpec (data series
// and settings), written as DIR/plots/NAME.gp with its .dat files and run.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "report.hpp"
#include "report_index.hpp"

namespace lookahead::suite {

struct Series {
  std::string title;
  std::vector<std::pair<double, double>> points;
  std::string style = "linespoints lw 2";
};

struct PlotSpec {
  std::string name;  // file stem
  std::string title, xlabel, ylabel;
  bool log_x = false;
  bool log_y = false;
  std::vector<std::string> settings;  // extra gnuplot lines (ranges, tics)
  std::vector<std::string> extra;     // extra plot elements ("x title 'diagonal'")
  std::vector<Series> series;
};

// Writes the data and the script, runs gnuplot; returns the PNG. Throws std::runtime_error.
std::filesystem::path draw(const std::filesystem::path& gnuplot,
                           const std::filesystem::path& plot_dir, const PlotSpec& spec);

// Problems solved within a time, per configuration, log x up to the time limit.
PlotSpec cactus_plot(const ReportIndex& index, double time_floor);

// Configuration b against a, one point per problem and a colour per domain; `metric` is
// "time", "expansions" or "cost". Runs that failed sit on the border.
PlotSpec scatter_plot(const ReportIndex& index, const std::string& a, const std::string& b,
                      const std::string& metric, double time_floor);

// Runtime and plan length of one domain against the chosen size; nullopt with a reason
// (in `why`) when its problems have no such size.
std::vector<PlotSpec> domain_plots(const ReportIndex& index, const std::string& domain,
                                   SizeAxis axis, double time_floor, std::string& why);

// Safe as a file name part.
std::string slug(const std::string& text);

}  // namespace lookahead::suite
