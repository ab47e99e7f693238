// Loading a ChainModel from URDF with urdfdom: walk from the tip up to the base, fold fixed
// joints into the next joint's origin, and turn every failure into a ModelError with a cause.
#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <limits>
#include <mutex>

#include "lookahead/robot/kinematics/chain_model.hpp"
#include "lookahead/support/input_file.hpp"
#include "lookahead/support/utf8_text.hpp"
#include "lookahead/support/xml_depth.hpp"
#include "urdf_joint_graph.hpp"

namespace lookahead::robot::kinematics {

namespace {

// urdfdom reports its parse errors through console_bridge; collect them so that the
// exception names the actual problem instead of printing it to stderr.
class CollectingOutput : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) {
      if (!messages.empty()) messages += "; ";
      messages += text;
    }
  }
  std::string messages;
};

std::mutex& console_mutex() {
  static std::mutex mutex;
  return mutex;
}

Eigen::Isometry3d to_isometry(const urdf::Pose& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  t.linear() =
      Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
          .normalized()
          .toRotationMatrix();
  return t;
}

// tinyxml recurses once per nested element and trusts its input to be text, and urdfdom
// leaks or loops on joint graphs that are not trees: refuse those before either sees them.
void refuse_untrusted_text(const std::string& urdf_xml, const std::string& source_name) {
  const std::size_t depth = support::xml_element_depth(urdf_xml);
  if (depth > support::kMaxXmlDepth) {
    throw ModelError(ModelErrorCause::malformed_urdf,
                     source_name + ": malformed URDF: elements nested " + std::to_string(depth) +
                         " deep, the limit is " + std::to_string(support::kMaxXmlDepth));
  }
  if (const auto at = support::first_invalid_utf8(urdf_xml)) {
    throw ModelError(ModelErrorCause::malformed_urdf,
                     source_name + ": malformed URDF: not UTF-8 text (byte " +
                         std::to_string(*at) + " is NUL or not part of a UTF-8 character)");
  }
  if (const auto problem = detail::joint_graph_problem(urdf_xml)) {
    throw ModelError(ModelErrorCause::malformed_urdf,
                     source_name + ": malformed URDF: " + *problem);
  }
}

urdf::ModelInterfaceSharedPtr parse_model(const std::string& urdf_xml,
                                          const std::string& source_name) {
  urdf::ModelInterfaceSharedPtr model;
  std::string parser_messages;
  {
    std::lock_guard<std::mutex> lock(console_mutex());
    CollectingOutput output;
    console_bridge::OutputHandler* previous = console_bridge::getOutputHandler();
    console_bridge::useOutputHandler(&output);
    try {
      model = urdf::parseURDF(urdf_xml);
    } catch (const std::exception& error) {
      output.messages += error.what();
      model.reset();
    }
    console_bridge::useOutputHandler(previous);
    parser_messages = output.messages;
  }
  if (!model) {
    throw ModelError(ModelErrorCause::malformed_urdf,
                     source_name + ": malformed URDF" +
                         (parser_messages.empty() ? std::string() : ": " + parser_messages));
  }
  return model;
}

// The joints from the base down to the tip.
std::vector<urdf::JointConstSharedPtr> joints_down_to_tip(const urdf::ModelInterface& model,
                                                          const std::string& base_link,
                                                          const std::string& tip_link,
                                                          const std::string& source_name) {
  const auto unknown = [&](const std::string& role, const std::string& name) {
    return ModelError(ModelErrorCause::unknown_link, source_name + ": " + role + " link '" + name +
                                                         "' is not in robot '" + model.getName() +
                                                         "'");
  };
  if (!model.getLink(base_link)) throw unknown("base", base_link);
  if (!model.getLink(tip_link)) throw unknown("tip", tip_link);
  std::vector<urdf::JointConstSharedPtr> reversed;
  urdf::LinkConstSharedPtr link = model.getLink(tip_link);
  while (link && link->name != base_link) {
    if (!link->parent_joint) {
      throw ModelError(
          ModelErrorCause::broken_chain,
          source_name + ": tip link '" + tip_link + "' is not below base link '" + base_link + "'");
    }
    if (reversed.size() > model.joints_.size()) {
      throw ModelError(ModelErrorCause::broken_chain,
                       source_name + ": the joints above tip link '" + tip_link + "' form a cycle");
    }
    reversed.push_back(link->parent_joint);
    link = model.getLink(link->parent_joint->parent_link_name);
  }
  if (!link) {
    throw ModelError(ModelErrorCause::broken_chain, source_name + ": chain from '" + tip_link +
                                                        "' breaks before '" + base_link + "'");
  }
  return {reversed.rbegin(), reversed.rend()};
}

JointType actuated_type(const urdf::Joint& joint, const std::string& source_name) {
  switch (joint.type) {
    case urdf::Joint::REVOLUTE:
      return JointType::revolute;
    case urdf::Joint::CONTINUOUS:
      return JointType::continuous;
    case urdf::Joint::PRISMATIC:
      return JointType::prismatic;
    default:
      throw ModelError(ModelErrorCause::unsupported_joint,
                       source_name + ": joint '" + joint.name +
                           "' is floating or planar, which a serial chain cannot use");
  }
}

// An actuated joint whose origin is `origin`, checked alone so that the message names the file.
ChainJoint chain_joint(const urdf::Joint& joint, const Eigen::Isometry3d& origin,
                       const std::string& source_name) {
  ChainJoint out;
  out.name = joint.name;
  out.origin = origin;
  out.type = actuated_type(joint, source_name);
  out.axis = Eigen::Vector3d(joint.axis.x, joint.axis.y, joint.axis.z);
  if (out.axis.norm() < 1e-12) {
    throw ModelError(ModelErrorCause::invalid_limits,
                     source_name + ": joint '" + joint.name + "' has a zero axis");
  }
  out.axis.normalize();
  if (out.type == JointType::continuous) {
    out.lower = -std::numeric_limits<double>::infinity();
    out.upper = std::numeric_limits<double>::infinity();
  } else {
    if (!joint.limits) {
      throw ModelError(ModelErrorCause::invalid_limits,
                       source_name + ": joint '" + joint.name + "' has no <limit>");
    }
    out.lower = joint.limits->lower;
    out.upper = joint.limits->upper;
  }
  out.max_velocity = joint.limits ? joint.limits->velocity : 0.0;
  try {
    ChainModel({}, {}, {out}, Eigen::Isometry3d::Identity());
  } catch (const ModelError& error) {
    throw ModelError(error.cause(), source_name + ": " + error.what());
  }
  return out;
}

}  // namespace

ChainModel load_chain_from_string(const std::string& urdf_xml, const std::string& base_link,
                                  const std::string& tip_link, const std::string& source_name) {
  refuse_untrusted_text(urdf_xml, source_name);
  const urdf::ModelInterfaceSharedPtr model = parse_model(urdf_xml, source_name);
  std::vector<ChainJoint> joints;
  Eigen::Isometry3d pending = Eigen::Isometry3d::Identity();  // fixed transforms not yet used
  for (const auto& joint : joints_down_to_tip(*model, base_link, tip_link, source_name)) {
    const Eigen::Isometry3d origin = to_isometry(joint->parent_to_joint_origin_transform);
    if (joint->type == urdf::Joint::FIXED) {
      pending = pending * origin;
      continue;
    }
    joints.push_back(chain_joint(*joint, pending * origin, source_name));
    pending = Eigen::Isometry3d::Identity();
  }
  if (joints.empty()) {
    throw ModelError(
        ModelErrorCause::empty_chain,
        source_name + ": chain '" + base_link + "' -> '" + tip_link + "' has no actuated joint");
  }
  return ChainModel(base_link, tip_link, std::move(joints), pending);
}

ChainModel load_chain_from_file(const std::string& path, const std::string& base_link,
                                const std::string& tip_link) {
  std::string text;
  try {
    text = support::read_input_file(path);
  } catch (const support::InputFileError& error) {
    throw ModelError(error.problem() == support::InputFileProblem::NotFound
                         ? ModelErrorCause::file_not_found
                         : ModelErrorCause::unreadable_file,
                     std::string(error.what()) + " (URDF file)");
  }
  return load_chain_from_string(text, base_link, tip_link, path);
}

}  // namespace lookahead::robot::kinematics
