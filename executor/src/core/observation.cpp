#include "lookahead/executor/core/observation.hpp"

#include <cmath>
#include <sstream>

#include "lookahead/executor/core/skills.hpp"
#include "lookahead/executor/core/task_planner.hpp"

namespace lookahead::executor {

double distance(const Point3& a, const Point3& b) {
  return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) +
                   (a.z - b.z) * (a.z - b.z));
}

double planar_distance(const Point3& a, const Point3& b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

std::string format_point(const Point3& p) {
  std::ostringstream out;
  out.precision(3);
  out << std::fixed << "(" << p.x << ", " << p.y << ", " << p.z << ")";
  return out.str();
}

const char* to_string(SkillStatus status) {
  switch (status) {
    case SkillStatus::succeeded:
      return "succeeded";
    case SkillStatus::grasp_failed:
      return "grasp failed";
    case SkillStatus::unreachable:
      return "unreachable";
    case SkillStatus::hardware_error:
      return "hardware error";
  }
  return "unknown";
}

const char* to_string(PlanningStatus status) {
  switch (status) {
    case PlanningStatus::solved:
      return "solved";
    case PlanningStatus::unsolvable:
      return "unsolvable";
    case PlanningStatus::gave_up:
      return "gave up";
  }
  return "unknown";
}

}  // namespace lookahead::executor
