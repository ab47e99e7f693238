#include "report_plots.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "lookahead/support/output_file.hpp"
#include "process.hpp"

namespace lookahead::suite {

namespace fs = std::filesystem;

namespace {

std::string gnuplot_string(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

void write_file(const fs::path& file, const std::string& text) {
  try {
    support::write_output_file(file.string(), text);
  } catch (const support::OutputFileError& e) {
    throw SuiteIoError(e.what());
  }
}

void run_gnuplot(const fs::path& gnuplot, const fs::path& script) {
  ProcessSpec spec;
  spec.argv = {gnuplot.string(), script.string()};
  spec.stdout_path = script.string() + ".log";
  spec.stderr_path = script.string() + ".log";
  spec.time_limit_s = 60;
  spec.limit_address_space = false;
  ProcessResult result = run_process(spec);
  if (result.termination != Termination::exited || result.exit_code != 0) {
    std::ifstream log(spec.stderr_path);
    std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
    throw std::runtime_error("gnuplot failed on " + script.string() + " (exit " +
                             std::to_string(result.exit_code) + "): " + text);
  }
}

// One point style a domain: ten colours and seven filled or open marks, cycled together (10
// and 7 share no factor), so no two of the first 70 domains look alike.
std::string domain_point_style(std::size_t domain_index) {
  static constexpr std::array<const char*, 10> kColours = {
      "#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
      "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
  static constexpr std::array<int, 7> kMarks = {7, 5, 9, 11, 13, 1, 2};
  return "points pt " + std::to_string(kMarks[domain_index % kMarks.size()]) +
         " ps 1.2 lc rgb \"" + kColours[domain_index % kColours.size()] + "\"";
}

std::string number(double v) {
  std::ostringstream out;
  out.precision(10);
  out << v;
  return out.str();
}

// A run's value for a scatter plot, nullopt when it failed.
std::optional<double> metric_of(const RunRecord* r, const std::string& metric, double floor) {
  if (!is_solved(r)) return std::nullopt;
  if (metric == "time") return std::max(r->wall_time, floor);
  if (metric == "expansions") {
    if (!r->expansions) return std::nullopt;
    return std::max(1.0, static_cast<double>(*r->expansions));
  }
  if (!r->cost) return std::nullopt;
  return std::max(1.0, *r->cost);  // log axes: a zero-cost plan sits at 1
}

// The size of a problem on `axis`, from any of its records.
std::optional<double> problem_size(const ReportIndex& index, const std::string& domain,
                                   const std::string& problem, SizeAxis axis) {
  for (const auto& c : index.configs) {
    const RunRecord* r = index.find(domain, problem, c);
    if (r == nullptr) continue;
    if (axis == SizeAxis::objects && r->objects > 0) return r->objects;
    if (axis == SizeAxis::operators && r->ground_operators) {
      return static_cast<double>(*r->ground_operators);
    }
    if (axis == SizeAxis::name && r->size) return static_cast<double>(*r->size);
  }
  return std::nullopt;
}

// Whole-number ticks over [lo, hi] (sizes are counts).
std::vector<std::string> integer_axis(double lo, double hi) {
  const double step = std::max(1.0, std::ceil((hi - lo) / 10));
  return {"set xtics " + number(step), "set format x \"%.0f\"",
          "set xrange [" + number(lo - step / 2) + ":" + number(hi + step / 2) + "]"};
}

}  // namespace

std::string slug(const std::string& text) {
  std::string out;
  for (char c : text) {
    out += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_') ? c : '_';
  }
  return out;
}

fs::path draw(const fs::path& gnuplot, const fs::path& plot_dir, const PlotSpec& spec) {
  const fs::path png = plot_dir / (spec.name + ".png");
  const fs::path script = plot_dir / (spec.name + ".gp");
  std::ostringstream gp;
  gp << "set terminal pngcairo size 900,600 noenhanced\n"
     << "set output " << gnuplot_string(png.string()) << "\n"
     << "set title " << gnuplot_string(spec.title) << "\n"
     << "set xlabel " << gnuplot_string(spec.xlabel) << "\n"
     << "set ylabel " << gnuplot_string(spec.ylabel) << "\n"
     << "set key outside right top\nset grid\n";
  if (spec.log_x) gp << "set logscale x\n";
  if (spec.log_y) gp << "set logscale y\n";
  for (const auto& s : spec.settings) gp << s << "\n";
  std::vector<std::string> parts;
  for (std::size_t i = 0; i < spec.series.size(); ++i) {
    const Series& series = spec.series[i];
    if (series.points.empty()) continue;
    const fs::path data = plot_dir / (spec.name + "-" + std::to_string(i) + ".dat");
    std::string text = "# " + series.title + "\n";
    for (auto [x, y] : series.points) text += number(x) + " " + number(y) + "\n";
    write_file(data, text);
    parts.push_back(gnuplot_string(data.string()) + " using 1:2 with " + series.style +
                    " title " + gnuplot_string(series.title));
  }
  if (parts.empty()) {
    // Nothing solved: an empty frame that says so, rather than no file.
    gp << "set label 1 \"no solved runs\" at graph 0.4, graph 0.5\nunset logscale\n"
       << "set xrange [0:1]\nset yrange [0:1]\nplot NaN notitle\n";
  } else {
    parts.insert(parts.end(), spec.extra.begin(), spec.extra.end());
    gp << "plot ";
    for (std::size_t i = 0; i < parts.size(); ++i) gp << (i ? ", \\\n     " : "") << parts[i];
    gp << "\n";
  }
  write_file(script, gp.str());
  run_gnuplot(gnuplot, script);
  if (!fs::is_regular_file(png) || fs::file_size(png) == 0) {
    throw std::runtime_error("gnuplot wrote no image for " + script.string());
  }
  return png;
}

PlotSpec cactus_plot(const ReportIndex& index, double time_floor) {
  PlotSpec spec{"coverage", "Problems solved within a time (cactus plot)",
                "time per problem (s, wall clock)", "problems solved", true, false, {}, {}, {}};
  const double limit = std::max(index.time_limit, time_floor * 10);
  spec.settings.push_back("set xrange [" + number(time_floor) + ":" + number(limit) + "]");
  spec.settings.push_back("set yrange [0:" + number(static_cast<double>(index.problem_count()) * 1.05 + 1) + "]");
  spec.settings.push_back("set key inside left top");
  for (const auto& c : index.configs) {
    std::vector<double> times;
    for (const auto& [key, r] : index.by_key) {
      if (std::get<2>(key) == c && is_solved(r)) times.push_back(std::max(r->wall_time, time_floor));
    }
    std::sort(times.begin(), times.end());
    Series s{c, {{time_floor, 0}}, "steps lw 2"};
    for (std::size_t i = 0; i < times.size(); ++i) {
      s.points.emplace_back(times[i], static_cast<double>(i + 1));
    }
    s.points.emplace_back(limit, static_cast<double>(times.size()));  // flat to the limit
    spec.series.push_back(std::move(s));
  }
  return spec;
}

PlotSpec scatter_plot(const ReportIndex& index, const std::string& a, const std::string& b,
                      const std::string& metric, double time_floor) {
  const std::string unit = metric == "time" ? " (s)" : "";
  PlotSpec spec{"scatter-" + metric + "-" + slug(a) + "-" + slug(b),
                metric + ": " + b + " against " + a + " (failures on the border)",
                a + " " + metric + unit, b + " " + metric + unit, true, true, {}, {}, {}};
  // The largest value decides where the border goes.
  double low = metric == "time" ? time_floor : 1;
  double high = low * 10;
  for (const auto& [key, r] : index.by_key) {
    if (auto v = metric_of(r, metric, time_floor)) high = std::max(high, *v);
  }
  const double border =
      metric == "time" ? std::max(high, index.time_limit) * 1.5 : high * 3;
  spec.settings.push_back("set xrange [" + number(low / 1.5) + ":" + number(border * 1.2) + "]");
  spec.settings.push_back("set yrange [" + number(low / 1.5) + ":" + number(border * 1.2) + "]");
  spec.settings.push_back("set size square");
  spec.extra.push_back("x with lines lc rgb \"gray\" dt 2 title \"y = x\"");
  spec.extra.push_back(number(border) + " with lines lc rgb \"red\" dt 3 title \"failed\"");
  spec.settings.push_back("set arrow from " + number(border) + "," + number(low / 1.5) + " to " +
                          number(border) + "," + number(border * 1.2) +
                          " nohead lc rgb \"red\" dt 3");
  for (std::size_t i = 0; i < index.domains.size(); ++i) {
    const std::string& d = index.domains[i];
    Series s{d, {}, domain_point_style(i)};
    for (const auto& p : index.problems.at(d)) {
      auto va = metric_of(index.find(d, p, a), metric, time_floor);
      auto vb = metric_of(index.find(d, p, b), metric, time_floor);
      if (!va && !vb) continue;  // both failed: no information
      s.points.emplace_back(va.value_or(border), vb.value_or(border));
    }
    spec.series.push_back(std::move(s));
  }
  return spec;
}

std::vector<PlotSpec> domain_plots(const ReportIndex& index, const std::string& domain,
                                   SizeAxis axis, double time_floor, std::string& why) {
  const char* axis_name = axis == SizeAxis::objects     ? "objects"
                          : axis == SizeAxis::operators ? "ground operators"
                                                        : "size (number in the problem's name)";
  std::map<std::string, double> sizes;
  for (const auto& p : index.problems.at(domain)) {
    if (auto s = problem_size(index, domain, p, axis)) sizes[p] = *s;
  }
  if (sizes.empty()) {
    why = std::string("no ") + axis_name + " known for its problems" +
          (axis == SizeAxis::operators ? " (only our planner's statistics give them)" : "");
    return {};
  }
  double lo = 1e300;
  double hi = -1e300;
  for (const auto& [p, s] : sizes) {
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  }
  PlotSpec runtime{slug(domain) + "-runtime", domain + ": runtime (mean per size)", axis_name,
                   "wall time (s)", false, true, integer_axis(lo, hi), {}, {}};
  PlotSpec length{slug(domain) + "-length", domain + ": plan length (mean per size)", axis_name,
                  "plan length", false, false, integer_axis(lo, hi), {}, {}};
  for (const auto& c : index.configs) {
    std::map<double, std::pair<double, int>> time_at;    // size -> (sum, count)
    std::map<double, std::pair<double, int>> length_at;
    for (const auto& [p, s] : sizes) {
      const RunRecord* r = index.find(domain, p, c);
      if (!is_solved(r)) continue;
      auto& t = time_at[s];
      t.first += std::max(r->wall_time, time_floor);
      ++t.second;
      if (r->plan_length) {
        auto& l = length_at[s];
        l.first += static_cast<double>(*r->plan_length);
        ++l.second;
      }
    }
    Series t{c, {}};
    for (const auto& [s, v] : time_at) t.points.emplace_back(s, v.first / v.second);
    Series l{c, {}};
    for (const auto& [s, v] : length_at) l.points.emplace_back(s, v.first / v.second);
    runtime.series.push_back(std::move(t));
    length.series.push_back(std::move(l));
  }
  return {runtime, length};
}

}  // namespace lookahead::suite
