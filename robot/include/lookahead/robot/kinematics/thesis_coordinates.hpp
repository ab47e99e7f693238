#pragma once
// The thesis' coordinate systems (Section 4.2.4, Fig. 4.5) as pure conversions:
//   cylindrical robot coordinates (angle about the waist axis, radius, height)
//     <-> Cartesian robot coordinates (base frame, metres)
//     (IK) -> joint angles in radians, as the URDF and the solvers use them
//     <-> thesis joint convention: degrees in [0, 360], 180 = stretched (our URDF's zero),
//         0 = folded in on itself
//     <-> servo ticks, for any servo: ticks per revolution and the tick of the stretched pose
//         (Dynamixel MX: 4096 ticks per turn, stretched at 2048; AX-18A: 1024 ticks per 300
//         degrees, i.e. 1228.8 per turn, stretched at 512) and a mounting direction.
// The Dynamixel component's units map one to one: ticks_per_revolution =
// (max_position + 1) * 2 pi / position_range_rad of its control table, stretched_ticks = an arm
// config's zero_ticks, direction = its direction.
// SI units inside (rad, m); degrees and ticks only here, at the edge.
// Out-of-range inputs throw std::out_of_range naming the value and the range.
//
// Exceptions: std::out_of_range, as each function says.
#include <Eigen/Core>
#include <cstdint>

namespace lookahead::robot::kinematics {

struct CylindricalPoint {
  double angle = 0.0;   // rad, about the base z axis from +x towards +y, in (-pi, pi]
  double radius = 0.0;  // m, distance from the z axis, >= 0
  double height = 0.0;  // m, z
};

Eigen::Vector3d cartesian_from_cylindrical(const CylindricalPoint& point);
CylindricalPoint cylindrical_from_cartesian(const Eigen::Vector3d& point);

// Joint angle (rad, 0 = stretched) -> thesis degrees in [0, 360). Angles beyond a full turn
// either way wrap (a continuous waist); this never throws.
double thesis_degrees_from_joint(double joint_radians);
// Thesis degrees in [0, 360] -> joint angle in [-pi, pi]. Throws std::out_of_range outside.
double joint_from_thesis_degrees(double thesis_degrees);
Eigen::VectorXd thesis_degrees_from_joints(const Eigen::VectorXd& joints);
Eigen::VectorXd joints_from_thesis_degrees(const Eigen::VectorXd& degrees);

struct ServoScale {
  double ticks_per_revolution = 4096.0;  // MX series
  double stretched_ticks = 2048.0;       // register value at joint angle 0 (thesis 180 degrees)
  std::int32_t min_ticks = 0;            // valid register range, inclusive
  std::int32_t max_ticks = 4095;
  int direction = 1;  // +1: ticks grow with the joint angle, -1: servo mounted the other way
};

// Joint angle (rad) -> nearest register value; throws std::out_of_range when outside
// [min_ticks, max_ticks] or when the scale is invalid.
std::int32_t servo_ticks_from_joint(double joint_radians, const ServoScale& scale);
// Register value -> joint angle (rad); throws std::out_of_range outside [min_ticks, max_ticks].
double joint_from_servo_ticks(std::int32_t ticks, const ServoScale& scale);

}  // namespace lookahead::robot::kinematics
