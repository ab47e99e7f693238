#include "lookahead/planner/search/heuristic.hpp"

#include <stdexcept>

#include "blind.hpp"
#include "conditional_relaxation.hpp"
#include "ff.hpp"
#include "goal_count.hpp"
#include "hadd.hpp"
#include "hmax.hpp"
#include "lmcut.hpp"

namespace lookahead::planner {

std::unique_ptr<Heuristic> make_heuristic(HeuristicKind kind, const GroundTask& task) {
  if (task.has_conditional_effects() || task.has_axioms()) {
    switch (kind) {
      case HeuristicKind::HMax:
      case HeuristicKind::HAdd:
      case HeuristicKind::FF:
        return std::make_unique<detail::ConditionalRelaxationHeuristic>(task, kind);
      case HeuristicKind::LmCut:
        throw std::invalid_argument("lmcut does not support conditional effects or axioms");
      default:
        break;
    }
  }
  switch (kind) {
    case HeuristicKind::Blind:
      return std::make_unique<detail::BlindHeuristic>(task);
    case HeuristicKind::GoalCount:
      return std::make_unique<detail::GoalCountHeuristic>(task);
    case HeuristicKind::HMax:
      return std::make_unique<detail::HMaxHeuristic>(task);
    case HeuristicKind::HAdd:
      return std::make_unique<detail::HAddHeuristic>(task);
    case HeuristicKind::FF:
      return std::make_unique<detail::FFHeuristic>(task);
    case HeuristicKind::LmCut:
      return std::make_unique<detail::LmCutHeuristic>(task);
  }
  return nullptr;
}

}  // namespace lookahead::planner
