// libFuzzer entry point for IPC plan files: the reader and the validator over a fixed
// blocks-world problem. A plan may be refused (ParseError with a located diagnostic) or found
// invalid; nothing may crash, leak or hang.

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "lookahead/grammar/parser.hpp"
#include "lookahead/planner/planner.hpp"

namespace {

const char* const kDomain = R"((define (domain blocks)
  (:requirements :strips :typing :action-costs)
  (:types block)
  (:predicates (on ?x - block ?y - block) (ontable ?x - block) (clear ?x - block)
               (handempty) (holding ?x - block))
  (:functions (total-cost) - number)
  (:action pick-up :parameters (?x - block)
    :precondition (and (clear ?x) (ontable ?x) (handempty))
    :effect (and (not (ontable ?x)) (not (clear ?x)) (not (handempty)) (holding ?x)
                 (increase (total-cost) 1)))
  (:action stack :parameters (?x - block ?y - block)
    :precondition (and (holding ?x) (clear ?y))
    :effect (and (not (holding ?x)) (not (clear ?y)) (clear ?x) (handempty) (on ?x ?y)
                 (increase (total-cost) 2))))
)";

const char* const kProblem = R"((define (problem two) (:domain blocks)
  (:objects a b - block)
  (:init (clear a) (clear b) (ontable a) (ontable b) (handempty) (= (total-cost) 0))
  (:goal (on a b)) (:metric minimize (total-cost)))
)";

const lookahead::planner::PlanningProblem& problem() {
  static const auto loaded = lookahead::planner::load_strings(kDomain, kProblem);
  return loaded;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  std::vector<lookahead::planner::PlanStep> steps;
  try {
    steps = lookahead::planner::parse_ipc_plan(input, "fuzz.plan");
  } catch (const lookahead::grammar::ParseError& error) {
    if (error.diagnostics().empty()) {
      std::fprintf(stderr, "fuzz_plan: ParseError without diagnostics\n");
      std::abort();
    }
    return 0;
  }
  const auto result = lookahead::planner::validate(problem(), steps);
  if (!result.valid && result.message.empty() && result.unmet_goals.empty()) {
    std::fprintf(stderr, "fuzz_plan: invalid plan without a reason\n");
    std::abort();
  }
  return 0;
}
