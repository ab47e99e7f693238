// Reads only <robot>'s <joint> elements (name, parent link, child link) with tinyxml, the
// parser urdfdom itself uses, and walks parent links upward from every child.
#include "urdf_joint_graph.hpp"

#include <tinyxml.h>

#include <map>
#include <set>
#include <vector>

namespace lookahead::robot::kinematics::detail {

namespace {

struct JointEdge {
  std::string name;
  std::string parent;
  std::string child;
};

std::string link_attribute(const TiXmlElement& joint, const char* role) {
  const TiXmlElement* element = joint.FirstChildElement(role);
  const char* link = element != nullptr ? element->Attribute("link") : nullptr;
  return link != nullptr ? link : "";
}

std::vector<JointEdge> read_joints(const TiXmlElement& robot) {
  std::vector<JointEdge> joints;
  for (const TiXmlElement* joint = robot.FirstChildElement("joint"); joint != nullptr;
       joint = joint->NextSiblingElement("joint")) {
    const char* name = joint->Attribute("name");
    JointEdge edge{name != nullptr ? name : "", link_attribute(*joint, "parent"),
                   link_attribute(*joint, "child")};
    // urdfdom refuses a joint without both links before it builds the tree.
    if (!edge.parent.empty() && !edge.child.empty()) joints.push_back(std::move(edge));
  }
  return joints;
}

std::string quoted(const std::string& name) { return "'" + name + "'"; }

}  // namespace

std::optional<std::string> joint_graph_problem(const std::string& urdf_xml) {
  TiXmlDocument document;
  document.Parse(urdf_xml.c_str());
  if (document.Error()) return std::nullopt;
  const TiXmlElement* robot = document.FirstChildElement("robot");
  if (robot == nullptr) return std::nullopt;

  std::map<std::string, const JointEdge*> parent_joint_of;  // child link -> its joint
  const std::vector<JointEdge> joints = read_joints(*robot);
  for (const JointEdge& joint : joints) {
    if (joint.parent == joint.child) {
      return "joint " + quoted(joint.name) + " connects link " + quoted(joint.child) +
             " to itself";
    }
    const auto [it, inserted] = parent_joint_of.emplace(joint.child, &joint);
    if (!inserted) {
      return "link " + quoted(joint.child) + " is the child of two joints, " +
             quoted(it->second->name) + " and " + quoted(joint.name);
    }
  }
  // Each link has at most one parent now, so following parents from any link either ends at a
  // root or enters a cycle within as many steps as there are joints.
  std::set<std::string> below_a_root;
  for (const JointEdge& start : joints) {
    std::vector<std::string> path;
    std::string link = start.child;
    while (below_a_root.count(link) == 0) {
      const auto parent = parent_joint_of.find(link);
      if (parent == parent_joint_of.end()) break;
      path.push_back(link);
      if (path.size() > joints.size()) {
        return "the joints above link " + quoted(start.child) + " form a cycle (through joint " +
               quoted(parent->second->name) + ")";
      }
      link = parent->second->parent;
    }
    below_a_root.insert(path.begin(), path.end());
  }
  return std::nullopt;
}

}  // namespace lookahead::robot::kinematics::detail
