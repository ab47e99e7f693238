// The fruit binding from its data file: state estimation (table relations from perception,
// basket stack from the belief), object tracking (a moved fruit keeps its name), the goal
// following the objects present, skills for actions, exclusion of unreachable objects.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "lookahead/executor/core/table_stack_binding.hpp"

namespace lookahead::executor {
namespace {

TableStackConfig fruit_config() {
  return load_table_stack_config(
      std::string(LOOKAHEAD_SOURCE_DIR) + "/executor/bindings/fruit-stacking.json",
      LOOKAHEAD_SOURCE_DIR);
}

Observation scene(std::vector<ObservedObject> objects) {
  Observation o;
  o.objects = std::move(objects);
  o.objects.push_back(ObservedObject{"basket", 0.9, {0.30, -0.22, 0.05}, 100, {}});
  return o;
}

bool has(const SymbolicState& s, const std::string& atom) {
  return s.count(parse_atom(atom)) > 0;
}

TEST(FruitBinding, LoadsTheDataFile) {
  const TableStackConfig c = fruit_config();
  EXPECT_EQ(c.name, "fruit-stacking");
  EXPECT_TRUE(std::filesystem::exists(c.domain_path)) << c.domain_path;
  EXPECT_EQ(c.object_types.at("banana"), "banana");
  EXPECT_EQ(c.actions.size(), 7u);
  EXPECT_EQ(c.actions.at("remove").kind, StackActionRule::Kind::take_out);
  EXPECT_EQ(c.actions.at("insert-apple").container_argument, 2u);
}

TEST(FruitBinding, BadFilesNameTheProblem) {
  EXPECT_THROW(load_table_stack_config("/nonexistent/binding.json", ""), BindingError);
  const auto path = std::filesystem::temp_directory_path() / "executor_bad_binding.json";
  { std::ofstream(path) << R"({"name": "x", "domain": "d.pddl"})"; }
  try {
    load_table_stack_config(path.string(), "");
    FAIL() << "no error";
  } catch (const BindingError& error) {
    EXPECT_NE(std::string(error.what()).find("object_types"), std::string::npos) << error.what();
  }
  { std::ofstream(path) << "{ not json"; }
  EXPECT_THROW(load_table_stack_config(path.string(), ""), BindingError);
  std::filesystem::remove(path);
}

TEST(FruitBinding, EstimatesTableStateAndGoal) {
  TableStackBinding binding(fruit_config());
  const Estimate e = binding.estimate(scene({{"apple", 0.9, {0.25, 0.10, 0.04}, 50, {}},
                                             {"banana", 0.8, {0.35, 0.20, 0.02}, 50, {}},
                                             {"cup", 0.9, {0.30, 0.0, 0.05}, 50, {}}}));
  ASSERT_EQ(e.objects.size(), 3u);  // the cup is not part of the task
  EXPECT_EQ(e.objects[0], (SymbolicObject{"apple1", "apple"}));
  EXPECT_EQ(e.objects[1], (SymbolicObject{"banana1", "banana"}));
  EXPECT_EQ(e.objects[2], (SymbolicObject{"basket1", "basket"}));
  EXPECT_TRUE(has(e.state, "(on-table apple1)"));
  EXPECT_TRUE(has(e.state, "(on-table banana1)"));
  EXPECT_TRUE(has(e.state, "(empty basket1)"));
  EXPECT_EQ(e.state.size(), 3u);
  EXPECT_EQ(e.goal.size(), 2u);
  EXPECT_EQ(e.appeared.size(), 3u);
}

TEST(FruitBinding, BeliefTracksTheUnseenBasketStack) {
  TableStackBinding binding(fruit_config());
  binding.estimate(
      scene({{"apple", 0.9, {0.25, 0.10, 0.04}, 50, {}}, {"banana", 0.9, {0.35, 0.20, 0.02}, 50, {}}}));
  const GroundAction insert_banana{"insert-bottom", {"banana1", "basket1"}};
  SkillCall call = binding.skill_for(insert_banana);
  EXPECT_EQ(call.to_container, "basket1");
  EXPECT_NEAR(call.from.x, 0.35, 1e-9);
  EXPECT_NEAR(call.to.x, 0.30, 1e-9);
  EXPECT_NEAR(call.to.z, 0.01 + 0.02, 1e-9);
  binding.record_outcome(insert_banana, call, SkillOutcome{});
  const GroundAction insert_apple{"insert-apple", {"apple1", "banana1", "basket1"}};
  call = binding.skill_for(insert_apple);
  EXPECT_NEAR(call.to.z, 0.01 + 0.04 + 0.04, 1e-9);
  binding.record_outcome(insert_apple, call, SkillOutcome{});
  // Nothing is visible on the table any more; the basket's contents come from the belief.
  const Estimate e = binding.estimate(scene({}));
  EXPECT_TRUE(e.disappeared.empty());
  EXPECT_TRUE(has(e.state, "(bottom banana1 basket1)"));
  EXPECT_TRUE(has(e.state, "(on apple1 banana1)"));
  EXPECT_TRUE(has(e.state, "(top apple1 basket1)"));
  EXPECT_TRUE(has(e.state, "(well-placed apple1)"));
  EXPECT_TRUE(has(e.state, "(well-placed banana1)"));
  EXPECT_FALSE(has(e.state, "(empty basket1)"));
  EXPECT_TRUE(satisfies(e.state, e.goal));
  EXPECT_EQ(binding.stack_of("basket1"), (std::vector<std::string>{"banana1", "apple1"}));
}

TEST(FruitBinding, BananaOnAppleIsNotWellPlaced) {
  TableStackBinding binding(fruit_config());
  binding.estimate(
      scene({{"apple", 0.9, {0.25, 0.10, 0.04}, 50, {}}, {"banana", 0.9, {0.35, 0.20, 0.02}, 50, {}}}));
  for (const GroundAction& a :
       {GroundAction{"insert-bottom", {"apple1", "basket1"}},
        GroundAction{"insert-banana-on-apple", {"banana1", "apple1", "basket1"}}}) {
    binding.record_outcome(a, binding.skill_for(a), SkillOutcome{});
  }
  const Estimate e = binding.estimate(scene({}));
  EXPECT_TRUE(has(e.state, "(well-placed apple1)"));
  EXPECT_FALSE(has(e.state, "(well-placed banana1)"));
  EXPECT_FALSE(satisfies(e.state, e.goal));
  // Taking the banana out: from the top of the stack to a free table spot.
  const GroundAction remove{"remove", {"banana1", "apple1", "basket1"}};
  const SkillCall call = binding.skill_for(remove);
  EXPECT_EQ(call.from_container, "basket1");
  EXPECT_NEAR(call.from.z, 0.01 + 0.08 + 0.02, 1e-9);
  EXPECT_TRUE(call.to_container.empty());
  EXPECT_GT(planar_distance(call.to, {0.25, 0.10, 0.0}), 0.05);
  binding.record_outcome(remove, call, SkillOutcome{});
  const Estimate after = binding.estimate(scene({{"banana", 0.9, call.to, 50, {}}}));
  EXPECT_TRUE(after.appeared.empty());  // recognised as banana1 where it was put
  EXPECT_TRUE(has(after.state, "(on-table banana1)"));
  EXPECT_TRUE(has(after.state, "(top apple1 basket1)"));
}

TEST(FruitBinding, MovedFruitKeepsItsNameAddedGetsANewOne) {
  TableStackBinding binding(fruit_config());
  binding.estimate(
      scene({{"apple", 0.9, {0.25, 0.10, 0.04}, 50, {}}, {"apple", 0.9, {0.40, 0.25, 0.04}, 50, {}}}));
  // apple2 moved by 15 cm, apple1 still; a banana appears.
  Estimate e = binding.estimate(scene({{"apple", 0.9, {0.251, 0.101, 0.04}, 50, {}},
                                       {"apple", 0.9, {0.30, 0.05, 0.04}, 50, {}},
                                       {"banana", 0.9, {0.20, 0.25, 0.02}, 50, {}}}));
  EXPECT_EQ(e.moved, (std::vector<std::string>{"apple2"}));
  EXPECT_EQ(e.appeared, (std::vector<std::string>{"banana1"}));
  EXPECT_NEAR(binding.position_of("apple2")->x, 0.30, 1e-9);
  // apple1 taken away.
  e = binding.estimate(
      scene({{"apple", 0.9, {0.30, 0.05, 0.04}, 50, {}}, {"banana", 0.9, {0.20, 0.25, 0.02}, 50, {}}}));
  EXPECT_EQ(e.disappeared, (std::vector<std::string>{"apple1"}));
  EXPECT_FALSE(binding.position_of("apple1").has_value());
  EXPECT_EQ(e.goal.size(), 2u);
}

TEST(FruitBinding, LowConfidenceAndBasketContentsAreIgnored) {
  TableStackBinding binding(fruit_config());
  const Estimate e = binding.estimate(
      scene({{"apple", 0.1, {0.25, 0.10, 0.04}, 50, {}}, {"apple", 0.9, {0.31, -0.21, 0.06}, 50, {}}}));
  EXPECT_EQ(e.objects.size(), 1u);  // just the basket
}

// The loop decides when an object is out of reach (ExecutionMonitor); the binding only leaves
// out what it can: an object on the table, not one in the basket that the stack names.
TEST(FruitBinding, UnreachableObjectLeavesTheProblemOnlyFromTheTable) {
  TableStackBinding binding(fruit_config());
  const auto table = [] {
    return scene({{"apple", 0.9, {0.80, 0.10, 0.04}, 50, {}}, {"banana", 0.9, {0.35, 0.20, 0.02}, 50, {}}});
  };
  binding.estimate(table());
  const GroundAction a{"insert-bottom", {"apple1", "basket1"}};
  SkillOutcome outcome;
  outcome.status = SkillStatus::unreachable;
  outcome.message = "no IK solution at (0.80, 0.10, 0.04)";
  binding.record_outcome(a, binding.skill_for(a), outcome);
  binding.record_outcome(a, binding.skill_for(a), outcome);
  EXPECT_TRUE(binding.estimate(table()).excluded.empty());  // reports alone leave nothing out
  const GroundAction b{"insert-bottom", {"banana1", "basket1"}};
  binding.record_outcome(b, binding.skill_for(b), SkillOutcome{});  // banana1 now in the basket
  EXPECT_FALSE(binding.exclude("banana1", "out of reach: test"));
  EXPECT_FALSE(binding.exclude("pear7", "out of reach: test"));
  ASSERT_TRUE(binding.exclude("apple1", "out of reach: no IK solution"));
  const Estimate e = binding.estimate(scene({{"apple", 0.9, {0.80, 0.10, 0.04}, 50, {}}}));
  ASSERT_EQ(e.excluded.size(), 1u);
  EXPECT_EQ(e.excluded[0].name, "apple1");
  EXPECT_EQ(e.excluded[0].reason, "out of reach: no IK solution");
  EXPECT_TRUE(e.appeared.empty());
  EXPECT_EQ(e.goal, (std::vector<Atom>{parse_atom("(well-placed banana1)")}));
}

// A left-out object seen moved comes back into the problem (a new position is a new chance),
// at most max_readmissions times; seen where it was, it stays out.
TEST(FruitBinding, LeftOutObjectSeenMovedComesBackBoundedly) {
  TableStackConfig config = fruit_config();
  ASSERT_EQ(config.max_readmissions, 2);
  TableStackBinding binding(config);
  const auto banana_at = [](double x) { return scene({{"banana", 0.9, {x, 0.20, 0.02}, 50, {}}}); };
  binding.estimate(banana_at(0.20));
  ASSERT_TRUE(binding.exclude("banana1", "grasp failed 3 times"));
  Estimate e = binding.estimate(banana_at(0.201));  // still: stays out
  EXPECT_EQ(e.excluded.size(), 1u);
  EXPECT_TRUE(e.readmitted.empty());
  EXPECT_TRUE(e.goal.empty());
  for (int time = 1; time <= 2; ++time) {
    e = binding.estimate(banana_at(0.20 + 0.05 * time));  // moved 5 cm: back in
    EXPECT_EQ(e.readmitted, (std::vector<std::string>{"banana1"})) << time;
    EXPECT_TRUE(e.excluded.empty()) << time;
    EXPECT_EQ(e.goal, (std::vector<Atom>{parse_atom("(well-placed banana1)")})) << time;
    ASSERT_TRUE(binding.exclude("banana1", "grasp failed 3 times"));
  }
  e = binding.estimate(banana_at(0.40));  // moved again, but the readmissions are used up
  EXPECT_EQ(e.moved, (std::vector<std::string>{"banana1"}));
  EXPECT_TRUE(e.readmitted.empty());
  EXPECT_EQ(e.excluded.size(), 1u);
}

// The binding file goes through the guarded reader: what is not a regular file within the
// input cap is refused with the file named, before the JSON parser reads anything.
TEST(FruitBinding, BindingFilesThatAreNotRegularOrTooLargeAreRefusedNamed) {
  const std::string source = LOOKAHEAD_SOURCE_DIR;
  auto message_of = [&](const std::string& path) {
    try {
      load_table_stack_config(path, source);
    } catch (const BindingError& error) {
      return std::string(error.what());
    }
    return std::string("no error");
  };
  const std::string directory = message_of(source + "/executor/bindings");
  EXPECT_EQ(directory.rfind(source + "/executor/bindings: not a regular file", 0), 0u) << directory;
  const std::string device = message_of("/dev/zero");
  EXPECT_EQ(device.rfind("/dev/zero: not a regular file", 0), 0u) << device;
  const std::string missing = message_of("/nonexistent/task.json");
  EXPECT_EQ(missing.rfind("/nonexistent/task.json: ", 0), 0u) << missing;
  const std::string file = source + "/executor/bindings/fruit-stacking.json";
  ASSERT_EQ(setenv("LOOKAHEAD_MAX_INPUT_BYTES", "1K", 1), 0);
  const std::string large = message_of(file);
  unsetenv("LOOKAHEAD_MAX_INPUT_BYTES");
  EXPECT_EQ(large.rfind(file + ": ", 0), 0u) << large;
  EXPECT_NE(large.find("1024"), std::string::npos) << large;  // the cap it is over
  EXPECT_EQ(message_of(file), "no error");
}

TEST(FruitBinding, ActionsWithoutSkillAreErrors) {
  TableStackBinding binding(fruit_config());
  binding.estimate(scene({{"apple", 0.9, {0.25, 0.10, 0.04}, 50, {}}}));
  EXPECT_THROW(binding.skill_for(GroundAction{"juggle", {"apple1"}}), BindingError);
  EXPECT_THROW(binding.skill_for(GroundAction{"insert-bottom", {"apple9", "basket1"}}),
               BindingError);
  // Removing what is not on top of the stack.
  EXPECT_THROW(binding.skill_for(GroundAction{"remove-bottom", {"apple1", "basket1"}}),
               BindingError);
}

TEST(Symbolic, AtomsAndDifferences) {
  EXPECT_EQ(parse_atom("(on a b)"), (Atom{"on", {"a", "b"}}));
  EXPECT_EQ(parse_atom("empty basket1"), (Atom{"empty", {"basket1"}}));
  EXPECT_EQ(to_string(Atom{"on", {"a", "b"}}), "(on a b)");
  EXPECT_THROW(parse_atom("(on a"), std::invalid_argument);
  EXPECT_THROW(parse_atom("()"), std::invalid_argument);
  const SymbolicState expected{parse_atom("(a)"), parse_atom("(b x)")};
  const SymbolicState observed{parse_atom("(b x)"), parse_atom("(c)")};
  const StateDifference d = difference(expected, observed);
  EXPECT_EQ(d.missing, (std::vector<Atom>{parse_atom("(a)")}));
  EXPECT_EQ(d.unexpected, (std::vector<Atom>{parse_atom("(c)")}));
  EXPECT_TRUE(difference(expected, expected).empty());
}

}  // namespace
}  // namespace lookahead::executor
