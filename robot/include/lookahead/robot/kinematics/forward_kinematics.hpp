#pragma once
// Forward kinematics and the geometric Jacobian of a ChainModel (thesis eq. 2.5: the tip pose
// is the product of the homogeneous transforms of every joint along the chain).
//
// The model is immutable; all scratch lives in a KinematicsWorkspace made for that model
// (one per thread). Nothing here allocates after the workspace is built.
//
//   KinematicsWorkspace ws(arm);
//   Eigen::Isometry3d tip = forward_kinematics(arm, q, ws);      // q: joint_count() values
//   Jacobian J; geometric_jacobian(arm, q, ws, J);              // 6 x joint_count()
//
// The Jacobian is expressed in the base frame with the reference point at the tip origin:
// rows 0-2 map joint rates to the tip's linear velocity (m/s), rows 3-5 to its angular
// velocity (rad/s). Column j of a revolute joint is [w_j x (p_tip - p_j); w_j], of a
// prismatic joint [w_j; 0], with w_j the joint axis and p_j the joint origin in the base frame.
//
// Exceptions: std::invalid_argument for a joint vector of the wrong size or a workspace made
//  for another model.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

#include "lookahead/robot/kinematics/chain_model.hpp"

namespace lookahead::robot::kinematics {

// Fixed-capacity joint vector and Jacobian: dynamic size up to kMaxJoints, no heap.
using JointVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, ChainModel::kMaxJoints, 1>;
using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, ChainModel::kMaxJoints>;

class KinematicsWorkspace {
 public:
  explicit KinematicsWorkspace(const ChainModel& model);

  // Filled by the last forward_kinematics / geometric_jacobian call (base frame).
  std::array<Eigen::Vector3d, ChainModel::kMaxJoints> joint_positions;
  std::array<Eigen::Vector3d, ChainModel::kMaxJoints> joint_axes;
  Eigen::Matrix3d tip_rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d tip_position = Eigen::Vector3d::Zero();

  // How each joint's rotation is applied: 0-2 = +x/+y/+z, 3-5 = -x/-y/-z, 6 = general axis.
  std::array<int, ChainModel::kMaxJoints> axis_codes{};
  const ChainModel* model = nullptr;
};

// Tip pose in the base frame. q must have joint_count() entries (checked: std::invalid_argument).
Eigen::Isometry3d forward_kinematics(const ChainModel& model,
                                     const Eigen::Ref<const Eigen::VectorXd>& q,
                                     KinematicsWorkspace& workspace);

// Geometric Jacobian at q (also updates the workspace's tip pose). J is resized to
// 6 x joint_count().
void geometric_jacobian(const ChainModel& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                        KinematicsWorkspace& workspace, Jacobian& jacobian);

// Convenience for callers without a workspace (allocates one on the stack).
Eigen::Isometry3d forward_kinematics(const ChainModel& model,
                                     const Eigen::Ref<const Eigen::VectorXd>& q);

}  // namespace lookahead::robot::kinematics
