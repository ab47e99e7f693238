#pragma once
// What the simulation's camera sees of a TableWorld: the perception::Scene the renderer draws
// (the basket, and the fruit on the table that are not scripted hidden) and the camera pose.
// SimWorld renders it every observation; tests use it to check perception on the same frames.
//
// Exceptions: none but std::bad_alloc.

#include <cstdint>

#include "lookahead/executor/core/table_world.hpp"
#include "lookahead/robot/perception/scene.hpp"

namespace lookahead::executor {

struct SimCamera {
  Point3 eye{Workspace::camera_x, Workspace::camera_y, Workspace::camera_z};  // robot frame, m
  Point3 target{0.22, 0.05, 0.0};
};

// The scene of `world` now; `frame_seed` seeds the sensor noise; `wooden` draws a wooden top.
robot::perception::Scene sim_scene(const TableWorld& world, const SimCamera& camera,
                                   unsigned frame_seed, bool wooden);

}  // namespace lookahead::executor
