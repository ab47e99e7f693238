#pragma once
// How a scenario's fruit lie on the table (issue 13): spread out as before, or with one pair
// of fruit close together in one of the layouts that are hard for tabletop perception.
//
//   spread                 every fruit at least Workspace::fruit_clearance from the others
//   touching               two fruit (of the classes drawn) touch
//   bananas-side-by-side   two bananas lie parallel, touching along their length
//   apple-against-banana   an apple rests against the inner (concave) side of a banana
//   partly-behind          the second fruit touches the first on the side away from the
//                          simulated Kinect, so that the first hides part of it
//
// The pair is placed first, with the seeded generator of the table world (one draw per
// statement, so a seed gives the same table with any compiler); the other fruit then keep the
// usual clearance from both. The fruit of a pair touch: two apples 1 mm apart, an apple on a
// banana's tube, two parallel (curved) bananas at their tips, 5 mm apart at their middles.
//
// Exceptions: parse_layout throws std::invalid_argument for an unknown name; place_pair throws
//  WorldError when the workspace has no room for the pair.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "lookahead/executor/core/skills.hpp"
#include "lookahead/executor/core/table_world.hpp"

namespace lookahead::executor {

enum class Layout { spread, touching, bananas_side_by_side, apple_against_banana, partly_behind };

const char* to_string(Layout layout);
// The layouts and how a seed chooses one, for the programs' --help (lines of text).
std::string describe_layouts();
std::vector<std::string> layout_names();
Layout parse_layout(const std::string& name);
// The layout a seed draws when none is asked for: a rule on the seed, not a random draw, so
// that the spread seeds keep the tables they always had. Consecutive seed pairs (1-2, 3-4,
// ...) share a layout, so every layout comes on a plain (odd seed) and a wooden (even) top.
Layout layout_for_seed(std::uint32_t seed);

// The classes the pair of `layout` needs, from the two classes drawn for it. Where the
// scenario allows no other classes (`classes_fixed`) the drawn ones are kept and `layout`
// becomes the banana layout they allow (two bananas: side by side; one: apple against
// banana), or `touching` when they are apples.
std::array<std::string, 2> pair_classes(Layout& layout, const std::array<std::string, 2>& drawn,
                                        bool classes_fixed);

struct PlacedFruit {
  std::string object_class;
  Point3 position;  // centre, z = half the fruit's height
  double yaw = 0.0;
};

// The pair of `layout` (not spread) on free table of `world`, drawn from its generator;
// `camera_eye` is where the camera looks from (partly-behind).
std::array<PlacedFruit, 2> place_pair(Layout layout, const std::array<std::string, 2>& classes,
                                      TableWorld& world, const Point3& camera_eye);

}  // namespace lookahead::executor
