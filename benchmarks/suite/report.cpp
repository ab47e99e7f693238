#include "report.hpp"

#include <unistd.h>

#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "lookahead/support/output_file.hpp"
#include "report_plots.hpp"
#include "report_tables.hpp"

namespace lookahead::suite {

namespace fs = std::filesystem;

namespace {

fs::path gnuplot_program(const ReportOptions& options) {
  if (!options.gnuplot.empty()) return options.gnuplot;
  auto found = find_in_path("gnuplot");
  if (!found) throw std::runtime_error("gnuplot not found on PATH (install gnuplot-nox)");
  return *found;
}

// Every plot of the report; what cannot be drawn is named with the reason.
void draw_plots(const ReportContext& c, ReportFiles& files) {
  const fs::path gnuplot = gnuplot_program(c.options);
  const fs::path plot_dir = c.options.dir / "plots";
  std::error_code ec;
  fs::create_directories(plot_dir, ec);
  if (ec) throw SuiteIoError("cannot create " + plot_dir.string() + ": " + ec.message());
  files.plots.push_back(draw(gnuplot, plot_dir, cactus_plot(c.index, kTimeFloor)));
  if (c.index.configs.size() >= 2) {
    const auto [a, b] = compared_pair(c);
    for (const char* metric : {"time", "expansions", "cost"}) {
      files.plots.push_back(draw(gnuplot, plot_dir, scatter_plot(c.index, a, b, metric, kTimeFloor)));
    }
  } else {
    files.plots_not_drawn.push_back("Not drawn: scatter plots (only one configuration in the results)");
  }
  for (const auto& d : c.index.domains) {
    std::string why;
    auto specs = domain_plots(c.index, d, c.options.size_axis, kTimeFloor, why);
    if (specs.empty() && c.options.size_axis == SizeAxis::objects) {
      // Problems that declare no objects (constants in the domain): ground operators instead.
      std::string why_not_operators;
      specs = domain_plots(c.index, d, SizeAxis::operators, kTimeFloor, why_not_operators);
      if (!specs.empty()) {
        files.plots_not_drawn.push_back(d + ": plotted by ground operators (" + why + ")");
      }
    }
    if (specs.empty()) files.plots_not_drawn.push_back("Not drawn: " + d + ": " + why);
    for (const auto& spec : specs) files.plots.push_back(draw(gnuplot, plot_dir, spec));
  }
}

}  // namespace

std::optional<SizeAxis> parse_size_axis_text(const std::string& text) {
  if (text == "objects") return SizeAxis::objects;
  if (text == "operators") return SizeAxis::operators;
  if (text == "name") return SizeAxis::name;
  return std::nullopt;
}

SizeAxis parse_size_axis(const std::string& text) {
  auto axis = parse_size_axis_text(text);
  if (!axis) throw std::invalid_argument("--size takes objects, operators or name, not " + text);
  return *axis;
}

std::optional<fs::path> find_in_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return std::nullopt;
  std::istringstream in(path);
  std::string dir;
  while (std::getline(in, dir, ':')) {
    fs::path candidate = fs::path(dir.empty() ? "." : dir) / program;
    if (fs::is_regular_file(candidate) && ::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return std::nullopt;
}

std::string render_markdown(const std::vector<RunRecord>& records, const ReportOptions& options,
                            const ReportFiles& files) {
  const ReportIndex index = make_index(records, options.dir);
  const ReferenceCosts reference = options.reference_costs.empty()
                                       ? ReferenceCosts{}
                                       : load_reference_costs(options.reference_costs);
  const ReportContext c{records, index, options, reference};
  std::ostringstream md;
  write_header(md, c);
  write_invalid_plans(md, c);
  write_coverage(md, c);
  write_outcomes(md, c);
  write_scores(md, c);
  write_common_means(md, c);
  write_comparison(md, c);
  write_reference_check(md, c);
  write_plot_list(md, c, files);
  write_per_problem(md, c);
  return md.str();
}

ReportFiles write_report(const ReportOptions& options) {
  std::vector<RunRecord> records = load_results(options.dir);
  if (records.empty()) {
    throw std::runtime_error("no results in " + (options.dir / "results.jsonl").string());
  }
  ReportFiles files;
  if (options.plots) {
    const ReportIndex index = make_index(records, options.dir);
    const ReferenceCosts none;
    draw_plots(ReportContext{records, index, options, none}, files);
  }
  files.markdown = options.dir / "report.md";
  try {
    support::write_output_file(files.markdown.string(), render_markdown(records, options, files));
  } catch (const support::OutputFileError& e) {
    throw SuiteIoError(e.what());
  }
  return files;
}

}  // namespace lookahead::suite
