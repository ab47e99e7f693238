#pragma once
// The joint graph of a URDF document, checked before urdfdom builds its link tree: urdfdom
// holds links by shared pointers in both directions, so a cycle of joints leaks the whole
// tree, and a joint from a link to itself yields a "tree" whose walk to the root never ends.
#include <optional>
#include <string>

namespace lookahead::robot::kinematics::detail {

// Why the joints of `urdf_xml` do not form a forest (a joint from a link to itself, a link
// that is the child of two joints, a cycle of joints), naming the joints; nothing when they
// do or when the document is not well-formed XML (urdfdom's parser reports that).
std::optional<std::string> joint_graph_problem(const std::string& urdf_xml);

}  // namespace lookahead::robot::kinematics::detail
