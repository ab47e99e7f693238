#include "lookahead/executor/core/reporting.hpp"

#include <cstdio>
#include <sstream>

#include <nlohmann/json.hpp>

namespace lookahead::executor {

namespace {

using nlohmann::json;

json atoms_json(const SymbolicState& state) {
  json list = json::array();
  for (const auto& atom : state) list.push_back(to_string(atom));
  return list;
}

json atoms_json(const std::vector<Atom>& atoms) {
  json list = json::array();
  for (const auto& atom : atoms) list.push_back(to_string(atom));
  return list;
}

json point_json(const Point3& p) {
  return json::array({p.x, p.y, p.z});
}

std::string milliseconds(double seconds) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f ms", seconds * 1e3);
  return buffer;
}

}  // namespace

void TraceWriter::on_step(const StepRecord& r) {
  json line;
  line["step"] = r.step;
  json observation = json::array();
  for (const auto& o : r.observation.objects) {
    observation.push_back({{"class", o.object_class},
                           {"confidence", o.confidence},
                           {"position", point_json(o.position)},
                           {"pixels", o.pixels}});
  }
  line["observation"] = {{"source", r.observation.source}, {"objects", observation}};
  line["estimated"] = atoms_json(r.estimate.state);
  line["expected"] = r.had_expectation ? atoms_json(r.expected) : json(nullptr);
  line["difference"] = {{"missing", atoms_json(r.difference.missing)},
                        {"unexpected", atoms_json(r.difference.unexpected)}};
  line["goal"] = atoms_json(r.estimate.goal);
  line["goal_changed"] = r.goal_changed;
  json excluded = json::array();
  for (const auto& e : r.estimate.excluded)
    excluded.push_back({{"object", e.name}, {"reason", e.reason}});
  line["changes"] = {{"appeared", r.estimate.appeared},
                     {"disappeared", r.estimate.disappeared},
                     {"moved", r.estimate.moved},
                     {"excluded", excluded},
                     {"readmitted", r.estimate.readmitted}};
  line["replanned"] = r.replanned;
  line["replan_reason"] = r.replan_reason;
  if (!r.excluded_now.empty()) line["excluded_now"] = r.excluded_now;
  if (r.replanned) {
    line["planning"] = {{"status", to_string(r.planning.status)},
                        {"reason", r.planning.reason},
                        {"seconds", r.planning.seconds},
                        {"ground_seconds", r.planning.ground_seconds},
                        {"search_seconds", r.planning.search_seconds},
                        {"operators", r.planning.operators},
                        {"facts", r.planning.facts},
                        {"expanded", r.planning.expanded}};
  }
  json plan = json::array();
  for (const auto& a : r.plan) plan.push_back(to_string(a));
  line["plan"] = plan;
  if (r.acted) {
    line["action"] = to_string(r.action);
    line["skill"] = {{"name", r.skill.skill},
                     {"object", r.skill.object},
                     {"from", point_json(r.skill.from)},
                     {"to", point_json(r.skill.to)},
                     {"to_container", r.skill.to_container},
                     {"from_container", r.skill.from_container}};
    line["outcome"] = {{"status", to_string(r.outcome.status)}, {"message", r.outcome.message}};
  } else {
    line["action"] = nullptr;
  }
  line["time"] = {{"detection", r.times.detection},
                  {"localisation", r.times.localisation},
                  {"estimation", r.times.estimation},
                  {"planning", r.times.planning},
                  {"motion", r.times.motion}};
  out_ << line.dump() << '\n';
}

void TraceWriter::write_result(const RunResult& result) {
  json excluded = json::array();
  for (const auto& e : result.excluded)
    excluded.push_back({{"object", e.name}, {"reason", e.reason}});
  json line = {{"result",
                {{"status", to_string(result.status)},
                 {"exit_code", exit_code(result.status)},
                 {"reason", result.reason},
                 {"actions", result.actions},
                 {"failed_actions", result.failed_actions},
                 {"plans", result.plans},
                 {"replans", result.replans},
                 {"excluded", excluded}}}};
  out_ << line.dump() << '\n';
  out_.flush();
}

void StepLog::on_step(const StepRecord& r) {
  std::ostringstream line;
  line << "step " << r.step << ": ";
  for (const auto& name : r.estimate.appeared) line << "[appeared " << name << "] ";
  for (const auto& name : r.estimate.disappeared) line << "[gone " << name << "] ";
  for (const auto& name : r.estimate.moved) line << "[moved " << name << "] ";
  for (const auto& name : r.estimate.readmitted) line << "[back in the problem " << name << "] ";
  if (!r.had_expectation) {
    line << "first observation";
  } else if (r.difference.empty()) {
    line << "observed = expected";
  } else {
    line << "observed != expected (" << r.difference.missing.size() << " missing, "
         << r.difference.unexpected.size() << " unexpected:";
    for (const auto& a : r.difference.missing) line << " -" << to_string(a);
    for (const auto& a : r.difference.unexpected) line << " +" << to_string(a);
    line << ")";
  }
  if (r.replanned) {
    line << "; replan (" << r.replan_reason << "): " << to_string(r.planning.status) << " in "
         << milliseconds(r.planning.seconds);
    if (r.planning.status == PlanningStatus::solved)
      line << ", " << r.planning.steps.size() << " steps";
  } else if (r.acted) {
    line << "; keep plan";
  }
  if (r.acted) {
    line << "; " << to_string(r.action) << " -> " << to_string(r.outcome.status);
    if (!r.outcome.ok()) line << " (" << r.outcome.message << ")";
  }
  line << "; detect " << milliseconds(r.times.detection) << ", localise "
       << milliseconds(r.times.localisation) << ", estimate " << milliseconds(r.times.estimation)
       << ", plan " << milliseconds(r.times.planning);
  if (r.acted) line << ", motion " << r.times.motion << " s";
  out_ << line.str() << '\n';
}

PhaseSummary summarise(const RunResult& result) {
  PhaseSummary s;
  for (const auto& r : result.steps) {
    s.total.detection += r.times.detection;
    s.total.localisation += r.times.localisation;
    s.total.estimation += r.times.estimation;
    s.total.planning += r.times.planning;
    s.total.motion += r.times.motion;
  }
  s.steps = static_cast<int>(result.steps.size());
  if (s.steps > 0) {
    const double n = s.steps;
    s.mean = PhaseTimes{s.total.detection / n, s.total.localisation / n, s.total.estimation / n,
                        s.total.planning / n, s.total.motion / n};
  }
  return s;
}

std::string final_table(const RunResult& result, const std::string& title) {
  const PhaseSummary s = summarise(result);
  std::ostringstream out;
  char row[160];
  out << "Performance: " << title << "\n";
  out << "(" << s.steps << " steps, " << result.actions << " actions, " << result.plans
      << " plans, " << result.replans << " replans; " << to_string(result.status) << ")\n";
  std::snprintf(row, sizeof row, "%-28s %16s %12s %12s\n", "Subtask", "Per step [s]", "Run [s]",
                "Thesis [s]");
  out << row;
  auto line = [&](const char* name, double mean, double total, const char* thesis) {
    std::snprintf(row, sizeof row, "%-28s %16.6f %12.6f %12s\n", name, mean, total, thesis);
    out << row;
  };
  line("Object detection", s.mean.detection, s.total.detection, "11.54");
  line("3D localization", s.mean.localisation, s.total.localisation, "17.38");
  line("State check and replan", s.mean.estimation + s.mean.planning,
       s.total.estimation + s.total.planning, "0.098");
  line("Total time", s.mean.detection + s.mean.localisation + s.mean.estimation + s.mean.planning,
       s.total.detection + s.total.localisation + s.total.estimation + s.total.planning, "29.02");
  line("Arm motion (not in thesis)", s.mean.motion, s.total.motion, "-");
  return out.str();
}

}  // namespace lookahead::executor
