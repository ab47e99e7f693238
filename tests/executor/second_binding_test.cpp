// A second, small task through the same loop, with its own binding and world written here:
// sort coloured blocks into the bin of their colour. Nothing of the loop or of the fruit
// binding is used or changed; the planner library gets a different domain with a static
// predicate (fits), which the prediction must keep.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "lookahead/executor/core/run_lookahead.hpp"
#include "lookahead/executor/planning/planner_adapter.hpp"

namespace lookahead::executor {
namespace {

constexpr const char* kDomain = R"(
(define (domain sort-by-colour)
  (:requirements :strips :typing)
  (:types block bin)
  (:predicates (loose ?x - block) (sorted ?x - block) (in ?x - block ?b - bin)
               (fits ?x - block ?b - bin))
  (:action store
    :parameters (?x - block ?b - bin)
    :precondition (and (loose ?x) (fits ?x ?b))
    :effect (and (not (loose ?x)) (in ?x ?b) (sorted ?x))))
)";

// Ground truth: blocks with a colour, either loose at a position or in a bin.
struct Block {
  std::string colour;
  Point3 position;
  std::string bin;  // empty while loose
};

class SortWorld : public ObservationSource, public SkillExecutor {
 public:
  std::vector<Block> blocks;
  std::map<std::string, Point3> bins{{"red", {0.5, -0.3, 0}}, {"blue", {0.5, 0.3, 0}}};
  int actions = 0;
  int add_after = -1;  // a person drops another red block after this many actions

  Observation observe() override {
    if (actions == add_after) {
      blocks.push_back(Block{"red", {0.2, 0.0, 0.02}, ""});
      add_after = -1;
    }
    Observation o;
    for (const auto& b : blocks) {
      if (b.bin.empty()) o.objects.push_back(ObservedObject{b.colour, 1.0, b.position, 0, {}});
    }
    for (const auto& [colour, at] : bins)
      o.objects.push_back(ObservedObject{colour + "-bin", 1.0, at, 0, {}});
    return o;
  }
  SkillOutcome execute(const SkillCall& call) override {
    ++actions;
    for (auto& b : blocks) {
      if (b.bin.empty() && planar_distance(b.position, call.from) < 0.01) {
        b.bin = call.to_container;
        return SkillOutcome{};
      }
    }
    return SkillOutcome{SkillStatus::grasp_failed, "no block there", 0.0};
  }
};

// The binding: colours become blocks, "<colour>-bin" detections become bins; a block fits the
// bin of its colour; the goal is every block sorted.
class SortBinding : public DomainBinding {
 public:
  explicit SortBinding(std::string domain_path) : domain_path_(std::move(domain_path)) {}
  std::string name() const override { return "sort-by-colour"; }
  std::string domain_path() const override { return domain_path_; }

  Estimate estimate(const Observation& observation) override {
    Estimate e;
    std::vector<std::string> seen;
    for (const auto& o : observation.objects) {
      if (o.object_class.size() > 4 && o.object_class.substr(o.object_class.size() - 4) == "-bin") {
        bins_[o.object_class] = o.position;
        continue;
      }
      // A loose block is known by its position (blocks do not move by themselves here).
      std::string name;
      for (const auto& [n, b] : blocks_) {
        if (!b.stored && planar_distance(b.position, o.position) < 0.01) name = n;
      }
      if (name.empty()) {
        name = "block" + std::to_string(blocks_.size() + 1);
        blocks_[name] = Known{o.object_class, o.position, false};
        e.appeared.push_back(name);
      }
    }
    for (const auto& [bin, at] : bins_) e.objects.push_back(SymbolicObject{bin, "bin"});
    for (const auto& [n, b] : blocks_) {
      e.objects.push_back(SymbolicObject{n, "block"});
      if (bins_.count(b.colour + "-bin") > 0) e.state.insert(Atom{"fits", {n, b.colour + "-bin"}});
      if (b.stored) {
        e.state.insert(Atom{"in", {n, b.colour + "-bin"}});
        e.state.insert(Atom{"sorted", {n}});
      } else {
        e.state.insert(Atom{"loose", {n}});
      }
      e.goal.push_back(Atom{"sorted", {n}});
    }
    std::sort(e.objects.begin(), e.objects.end());
    return e;
  }
  SkillCall skill_for(const GroundAction& action) const override {
    if (action.name != "store") throw BindingError("no skill for " + action.name);
    SkillCall call;
    call.skill = "pick-place";
    call.object = action.arguments.at(0);
    call.from = blocks_.at(call.object).position;
    call.to = bins_.at(action.arguments.at(1));
    call.to_container = action.arguments.at(1);
    return call;
  }
  void record_outcome(const GroundAction&, const SkillCall& call,
                      const SkillOutcome& outcome) override {
    if (outcome.ok()) blocks_.at(call.object).stored = true;
  }
  std::optional<Point3> position_of(const std::string& object) const override {
    const auto it = blocks_.find(object);
    if (it == blocks_.end()) return std::nullopt;
    return it->second.position;
  }

 private:
  struct Known {
    std::string colour;
    Point3 position;
    bool stored = false;
  };
  std::string domain_path_;
  std::map<std::string, Known> blocks_;
  std::map<std::string, Point3> bins_;
};

std::string write_domain() {
  const auto path = std::filesystem::temp_directory_path() / "executor_sort_by_colour.pddl";
  std::ofstream(path) << kDomain;
  return path.string();
}

TEST(SecondBinding, SortsBlocksThroughTheSameLoop) {
  const std::string domain = write_domain();
  SortBinding binding(domain);
  LibraryPlanner planner(binding.domain_path());
  SortWorld world;
  world.blocks = {{"red", {0.3, 0.1, 0.02}, ""},
                  {"blue", {0.3, -0.1, 0.02}, ""},
                  {"blue", {0.4, 0.0, 0.02}, ""}};
  world.add_after = 1;
  const RunResult r = run_lookahead(binding, planner, world, world);
  ASSERT_EQ(r.status, RunStatus::goal_reached) << r.reason;
  EXPECT_EQ(r.actions, 4);
  EXPECT_EQ(r.replans, 1);  // the dropped red block
  for (const auto& b : world.blocks) EXPECT_EQ(b.bin, b.colour + "-bin");
  // The static fact (fits ...) is part of every predicted state.
  for (const auto& step : r.steps) {
    if (step.had_expectation) {
      EXPECT_TRUE(step.expected.count(Atom{"fits", {"block1", "red-bin"}}) > 0);
    }
  }
  std::filesystem::remove(domain);
}

TEST(SecondBinding, ImpossibleWhenABinIsMissing) {
  const std::string domain = write_domain();
  SortBinding binding(domain);
  LibraryPlanner planner(binding.domain_path());
  SortWorld world;
  world.bins.erase("blue");
  world.blocks = {{"red", {0.3, 0.1, 0.02}, ""}, {"blue", {0.3, -0.1, 0.02}, ""}};
  const RunResult r = run_lookahead(binding, planner, world, world);
  EXPECT_EQ(r.status, RunStatus::no_plan) << r.reason;
  EXPECT_EQ(r.actions, 0);
  EXPECT_EQ(exit_code(r.status), 10);
  std::filesystem::remove(domain);
}

}  // namespace
}  // namespace lookahead::executor
