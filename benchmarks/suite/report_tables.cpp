#include "report_tables.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>

#include <nlohmann/json.hpp>

namespace lookahead::suite {

namespace fs = std::filesystem;

namespace {

std::string fmt(double v, const char* format = "%.3g") {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, v);
  return buffer;
}

std::string time_text(double s) {
  if (s < 0.01) return fmt(s, "%.4f");
  if (s < 10) return fmt(s, "%.2f");
  return fmt(s, "%.1f");
}

// A Markdown table cell: pipes would split it.
std::string md_cell(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '|') out += '\\';
    out += c == '\n' ? ' ' : c;
  }
  return out;
}

void table_head(std::ostream& md, const std::string& first, const std::vector<std::string>& cols,
                std::size_t left_columns = 1) {
  md << "| " << first << " |";
  for (const auto& c : cols) md << " " << c << " |";
  md << "\n|";
  for (std::size_t i = 0; i < left_columns; ++i) md << " --- |";
  for (std::size_t i = left_columns; i < cols.size() + 1; ++i) md << " ---: |";
  md << "\n";
}

// One row of scores after the leading cells ("domain | 5"), the best values in bold.
void score_row(std::ostream& md, const std::string& leading, const std::vector<double>& values,
               const char* format) {
  const double best = values.empty() ? 0 : *std::max_element(values.begin(), values.end());
  md << "| " << leading << " |";
  for (double v : values) {
    const std::string text = fmt(v, format);
    const bool bold = values.size() > 1 && best > 0 && std::abs(v - best) < 1e-9;
    md << " " << (bold ? "**" + text + "**" : text) << " |";
  }
  md << "\n";
}

}  // namespace

void write_header(std::ostream& md, const ReportContext& c) {
  md << "# " << c.options.title << "\n\n"
     << c.records.size() << " runs: " << c.index.problem_count() << " problems in "
     << c.index.domains.size() << " domains x " << c.index.configs.size()
     << " configurations; limits " << fmt(c.index.time_limit) << " s and "
     << c.index.memory_limit_mb << " MB per run. Source: `"
     << (c.options.dir / "results.jsonl").string() << "`.\n\n";
  std::ifstream in(c.options.dir / "configs.json");
  nlohmann::json list;
  try {
    if (in) list = nlohmann::json::parse(in);
  } catch (const std::exception&) {
    list = nullptr;
  }
  if (!list.is_array() || list.empty()) return;
  md << "| config | command |\n| --- | --- |\n";
  for (const auto& name : c.index.configs) {
    for (const auto& entry : list) {
      if (entry.value("name", "") == name) {
        md << "| " << name << " | `" << md_cell(entry.value("command", "")) << "` |\n";
      }
    }
  }
  md << "\n";
}

void write_invalid_plans(std::ostream& md, const ReportContext& c) {
  // Invalid plans first: they are bugs, not slowness.
  std::vector<const RunRecord*> invalid;
  for (const auto& r : c.records) {
    if (r.status == RunStatus::invalid) invalid.push_back(&r);
  }
  if (invalid.empty()) return;
  md << "## INVALID PLANS (" << invalid.size() << ")\n\n| domain | problem | config | validator |\n"
     << "| --- | --- | --- | --- |\n";
  for (const auto* r : invalid) {
    md << "| " << r->domain << " | " << r->problem << " | " << r->config << " | "
       << md_cell(r->note) << " |\n";
  }
  md << "\n";
}

void write_coverage(std::ostream& md, const ReportContext& c) {
  md << "## Coverage (solved problems; the best configuration of each domain in bold)\n\n"
     << "| domain | problems |";
  for (const auto& config : c.index.configs) md << " " << config << " |";
  md << "\n| --- | ---: |";
  for (std::size_t i = 0; i < c.index.configs.size(); ++i) md << " ---: |";
  md << "\n";
  std::vector<double> totals(c.index.configs.size(), 0);
  for (const auto& d : c.index.domains) {
    const auto& names = c.index.problems.at(d);
    std::vector<double> solved;
    for (std::size_t i = 0; i < c.index.configs.size(); ++i) {
      int n = 0;
      for (const auto& p : names) n += is_solved(c.index.find(d, p, c.index.configs[i])) ? 1 : 0;
      solved.push_back(n);
      totals[i] += n;
    }
    score_row(md, d + " | " + std::to_string(names.size()), solved, "%.0f");
  }
  score_row(md, "**sum** | **" + std::to_string(c.index.problem_count()) + "**", totals, "%.0f");
  md << "\n";
}

void write_outcomes(std::ostream& md, const ReportContext& c) {
  md << "## Outcomes per configuration\n\n";
  table_head(md, "config", {"solved", "unsolvable", "timeout", "memout", "invalid", "error",
                            "wall time of solved (s)"});
  for (const auto& config : c.index.configs) {
    std::map<RunStatus, int> counts;
    double time_sum = 0;
    for (const auto& r : c.records) {
      if (r.config != config) continue;
      ++counts[r.status];
      if (r.status == RunStatus::solved) time_sum += r.wall_time;
    }
    md << "| " << config << " | " << counts[RunStatus::solved] << " | "
       << counts[RunStatus::unsolvable] << " | " << counts[RunStatus::timeout] << " | "
       << counts[RunStatus::memout] << " | " << counts[RunStatus::invalid] << " | "
       << counts[RunStatus::error] << " | " << time_text(time_sum) << " |\n";
  }
  md << "\n";
}

void write_scores(std::ostream& md, const ReportContext& c) {
  const ScoreTable scores = compute_scores(c.index, c.reference);
  md << "## IPC scores\n\n"
     << "Quality: the best known cost (" << (c.reference.empty() ? "best of this run" :
                                             "reference costs or best of this run")
     << ") over the plan's cost, per solved problem. Agile: 1 for a solve within 1 s, "
        "1 - log(t)/log(T) up to the limit T, 0 unsolved. Sums per domain; best in bold.\n\n";
  for (const char* which : {"quality", "agile"}) {
    md << "### " << which << " score\n\n";
    table_head(md, "domain", c.index.configs);
    auto values = [&](const std::map<std::string, Score>& by_config) {
      std::vector<double> v;
      for (const auto& config : c.index.configs) {
        const Score& s = by_config.at(config);
        v.push_back(std::string(which) == "quality" ? s.quality : s.agile);
      }
      return v;
    };
    for (const auto& d : c.index.domains) score_row(md, d, values(scores.by_domain.at(d)), "%.2f");
    score_row(md, "**sum**", values(scores.total), "%.2f");
    md << "\n";
  }
}

void write_common_means(std::ostream& md, const ReportContext& c) {
  const CommonMeans means = common_geometric_means(c.index, kTimeFloor);
  md << "## Geometric means over the " << means.problems
     << " problems every configuration solved\n\n";
  if (means.problems == 0) return;
  table_head(md, "config", {"wall time (s)", "expansions"});
  for (const auto& config : c.index.configs) {
    auto e = means.expansions.find(config);
    md << "| " << config << " | " << fmt(means.time.at(config), "%.4g") << " | "
       << (e == means.expansions.end() ? std::string("-") : fmt(e->second, "%.4g")) << " |\n";
  }
  md << "\n";
}

std::pair<std::string, std::string> compared_pair(const ReportContext& c) {
  const auto& configs = c.index.configs;
  std::string a = c.options.compare_a.value_or(configs.size() > 0 ? configs[0] : "");
  std::string b = c.options.compare_b.value_or(configs.size() > 1 ? configs[1] : "");
  for (const auto& name : {a, b}) {
    if (std::find(configs.begin(), configs.end(), name) == configs.end()) {
      throw std::runtime_error("cannot compare: no results for configuration '" + name + "'");
    }
  }
  return {a, b};
}

void write_comparison(std::ostream& md, const ReportContext& c) {
  if (c.index.configs.size() < 2 && !c.options.compare_a && !c.options.compare_b) return;
  const auto [a, b] = compared_pair(c);
  md << "## " << b << " against " << a << " on commonly solved problems\n\n"
     << "Geometric means of " << b << "/" << a << " (below 1: " << b
     << " is faster or expands fewer states); wall-clock times, floored at " << kTimeFloor
     << " s.\n\n";
  table_head(md, "domain", {"both solved", "time ratio", "expansions ratio", "cost " + a,
                            "cost " + b});
  std::vector<std::pair<double, double>> all_times;
  std::vector<std::pair<double, double>> all_expansions;
  double all_cost_a = 0;
  double all_cost_b = 0;
  auto ratio = [](const std::vector<std::pair<double, double>>& pairs, double floor) {
    return pairs.empty() ? std::string("-") : fmt(geometric_mean_ratio(pairs, floor));
  };
  for (const auto& d : c.index.domains) {
    std::vector<std::pair<double, double>> times;
    std::vector<std::pair<double, double>> expansions;
    double cost_a = 0;
    double cost_b = 0;
    for (const auto& p : c.index.problems.at(d)) {
      const RunRecord* ra = c.index.find(d, p, a);
      const RunRecord* rb = c.index.find(d, p, b);
      if (!is_solved(ra) || !is_solved(rb)) continue;
      times.emplace_back(ra->wall_time, rb->wall_time);
      if (ra->expansions && rb->expansions && *ra->expansions > 0 && *rb->expansions > 0) {
        expansions.emplace_back(static_cast<double>(*ra->expansions),
                                static_cast<double>(*rb->expansions));
      }
      cost_a += ra->cost.value_or(0);
      cost_b += rb->cost.value_or(0);
    }
    if (times.empty()) continue;
    all_times.insert(all_times.end(), times.begin(), times.end());
    all_expansions.insert(all_expansions.end(), expansions.begin(), expansions.end());
    all_cost_a += cost_a;
    all_cost_b += cost_b;
    md << "| " << d << " | " << times.size() << " | " << ratio(times, kTimeFloor) << " | "
       << ratio(expansions, 1) << " | " << fmt(cost_a, "%g") << " | " << fmt(cost_b, "%g")
       << " |\n";
  }
  md << "| **all** | **" << all_times.size() << "** | **" << ratio(all_times, kTimeFloor)
     << "** | **" << ratio(all_expansions, 1) << "** | **" << fmt(all_cost_a, "%g") << "** | **"
     << fmt(all_cost_b, "%g") << "** |\n\n";
}

void write_reference_check(std::ostream& md, const ReportContext& c) {
  if (c.options.reference_costs.empty()) return;
  md << "## Plan costs against " << c.options.reference_costs.filename().string() << "\n\n"
     << "Solved runs whose problem has a reference cost. Below the reference means the "
        "reference is not optimal or the plan is wrong; above it, a suboptimal plan.\n\n";
  table_head(md, "config", {"checked", "equal", "above", "below"});
  std::vector<std::string> below_list;
  for (const auto& config : c.index.configs) {
    int checked = 0;
    int equal = 0;
    int above = 0;
    int below = 0;
    for (const auto& r : c.records) {
      if (r.config != config || r.status != RunStatus::solved || !r.cost) continue;
      auto it = c.reference.find({r.domain, r.problem});
      if (it == c.reference.end()) continue;
      ++checked;
      if (std::abs(*r.cost - it->second) < 1e-6) {
        ++equal;
      } else if (*r.cost > it->second) {
        ++above;
      } else {
        ++below;
        below_list.push_back(config + " on " + r.domain + "/" + r.problem + ": " +
                             fmt(*r.cost, "%g") + " < " + fmt(it->second, "%g"));
      }
    }
    md << "| " << config << " | " << checked << " | " << equal << " | " << above << " | "
       << below << " |\n";
  }
  md << "\n";
  for (const auto& b : below_list) md << "- BELOW REFERENCE: " << b << "\n";
  if (!below_list.empty()) md << "\n";
}

void write_plot_list(std::ostream& md, const ReportContext& c, const ReportFiles& files) {
  if (files.plots.empty() && files.plots_not_drawn.empty()) return;
  md << "## Plots\n\n";
  for (const auto& p : files.plots) {
    md << "![" << p.stem().string() << "](" << fs::relative(p, c.options.dir).string() << ")\n";
  }
  md << "\n";
  for (const auto& note : files.plots_not_drawn) md << "- " << note << "\n";
  if (!files.plots_not_drawn.empty()) md << "\n";
}

void write_per_problem(std::ostream& md, const ReportContext& c) {
  md << "## Per-problem results\n\nWall-clock time in seconds (plan length in parentheses), "
        "or the status of an unsolved run.\n\n";
  for (const auto& d : c.index.domains) {
    std::vector<std::string> cols = {"size", "objects", "operators"};
    cols.insert(cols.end(), c.index.configs.begin(), c.index.configs.end());
    md << "### " << d << "\n\n";
    table_head(md, "problem", cols);
    for (const auto& p : c.index.problems.at(d)) {
      const RunRecord* any = nullptr;
      std::optional<long> operators;
      for (const auto& config : c.index.configs) {
        const RunRecord* r = c.index.find(d, p, config);
        if (r != nullptr && any == nullptr) any = r;
        if (r != nullptr && r->ground_operators && !operators) operators = r->ground_operators;
      }
      md << "| " << p << " | " << (any && any->size ? std::to_string(*any->size) : "-") << " | "
         << (any ? std::to_string(any->objects) : "-") << " | "
         << (operators ? std::to_string(*operators) : "-") << " |";
      for (const auto& config : c.index.configs) {
        const RunRecord* r = c.index.find(d, p, config);
        if (r == nullptr) {
          md << " |";
        } else if (r->status == RunStatus::solved) {
          md << " " << time_text(r->wall_time) << " ("
             << (r->plan_length ? std::to_string(*r->plan_length) : "?") << ") |";
        } else {
          md << " " << to_string(r->status) << " |";
        }
      }
      md << "\n";
    }
    md << "\n";
  }
}

}  // namespace lookahead::suite
