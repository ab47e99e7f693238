#pragma once
// ChainModel: the immutable kinematic chain between a base link and a tip link of a URDF.
//
// What it is: the actuated joints of the chain in order from base to tip, each with a fixed
// origin transform (parent link frame -> joint frame, fixed joints of the URDF already folded
// in), a unit axis in the joint frame, a type and its limits, plus the fixed transform from the
// last joint to the tip link. SI units: metres, radians, metres/second or radians/second.
//
// How to use it:
//   const ChainModel arm = load_chain_from_file("robot/urdf/ur5.urdf", "base_link", "tool0");
//   arm.joint_count();                    // 6
//   arm.joints()[2].lower, .upper         // position limits (continuous: -inf/+inf)
// Forward kinematics and Jacobians live in forward_kinematics.hpp; they take the model and a
// KinematicsWorkspace (mutable scratch) so that one model is shared read-only by any number
// of threads, each with its own workspace.
//
// Errors: loading throws ModelError whose cause() says what went wrong (file missing,
// malformed XML/URDF, unknown link, tip not below base, unsupported joint type, bad limits) and
// whose what() names the file and the link or joint.
//
// Exceptions: load_chain_from_string, load_chain_from_file and the ChainModel constructor throw
//  ModelError with its cause (see above); the rest throws nothing.
#include <Eigen/Geometry>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace lookahead::robot::kinematics {

enum class JointType {
  revolute,    // rotation about the axis, position limits [lower, upper]
  continuous,  // rotation about the axis, unbounded (lower = -inf, upper = +inf)
  prismatic,   // translation along the axis, position limits [lower, upper]
};

// One actuated joint of the chain. `origin` maps the joint frame into the frame of the
// previous joint (or the chain base for the first joint); the joint motion is applied after it.
struct ChainJoint {
  std::string name;
  JointType type = JointType::revolute;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // unit length, in the joint frame
  double lower = 0.0;                               // rad or m
  double upper = 0.0;                               // rad or m
  double max_velocity = 0.0;                        // rad/s or m/s, 0 when the URDF gives none

  bool bounded() const { return type != JointType::continuous; }
};

enum class ModelErrorCause {
  file_not_found,
  unreadable_file,  // not a regular file (a directory, /dev/zero), too large, or a read error
  malformed_urdf,   // including elements nested deeper than support::kMaxXmlDepth
  unknown_link,
  broken_chain,       // the tip is not a descendant of the base
  unsupported_joint,  // floating or planar joint inside the chain
  invalid_limits,     // lower > upper, NaN, or zero-length axis
  empty_chain,        // no actuated joint between base and tip
};

class ModelError : public std::runtime_error {
 public:
  ModelError(ModelErrorCause cause, const std::string& message)
      : std::runtime_error(message), cause_(cause) {}
  ModelErrorCause cause() const { return cause_; }

 private:
  ModelErrorCause cause_;
};

class ChainModel {
 public:
  // Largest number of actuated joints; fixed so the solvers' scratch never allocates.
  static constexpr int kMaxJoints = 12;

  // Validates and stores the chain; throws ModelError (invalid_limits, empty_chain) otherwise.
  ChainModel(std::string base_link, std::string tip_link, std::vector<ChainJoint> joints,
             const Eigen::Isometry3d& tip_offset);

  int joint_count() const { return static_cast<int>(joints_.size()); }
  const std::vector<ChainJoint>& joints() const { return joints_; }
  // Last joint frame -> tip link frame.
  const Eigen::Isometry3d& tip_offset() const { return tip_offset_; }
  const std::string& base_link() const { return base_link_; }
  const std::string& tip_link() const { return tip_link_; }

  // Middle of the limits for bounded joints, 0 for continuous ones (the benchmark's seed).
  Eigen::VectorXd middle_configuration() const;
  // True when every bounded joint is within [lower - slack, upper + slack] and no entry is NaN.
  bool within_limits(const Eigen::VectorXd& q, double slack = 1e-9) const;
  // Moves a configuration inside the limits: revolute joints first by multiples of 2*pi, then
  // by clamping; continuous joints are normalised to [-pi, pi); prismatic joints are clamped.
  Eigen::VectorXd wrap_into_limits(const Eigen::VectorXd& q) const;

 private:
  std::string base_link_;
  std::string tip_link_;
  std::vector<ChainJoint> joints_;
  Eigen::Isometry3d tip_offset_;
};

// Wraps one joint value into its limits (see ChainModel::wrap_into_limits).
double wrap_joint_into_limits(const ChainJoint& joint, double value);

// Loads the chain base_link -> tip_link from URDF text or a URDF file (urdfdom).
ChainModel load_chain_from_string(const std::string& urdf_xml, const std::string& base_link,
                                  const std::string& tip_link,
                                  const std::string& source_name = "<string>");
ChainModel load_chain_from_file(const std::string& path, const std::string& base_link,
                                const std::string& tip_link);

}  // namespace lookahead::robot::kinematics
