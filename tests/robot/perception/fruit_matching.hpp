#pragma once
// Scoring detections against the true fruit of a rendered frame: every fruit must be found
// once, its centre within 2 cm across the viewing ray and 3 cm along it (the bounds);
// every other fruit detection is a false one. Baskets are neither.
#include <Eigen/Core>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "lookahead/robot/perception/detection.hpp"
#include "lookahead/robot/perception/localiser.hpp"

namespace perception_test {

using namespace lookahead::robot::perception;

struct TrueFruit {
  ObjectClass object_class = ObjectClass::apple;
  std::string name;
  Eigen::Vector3d centre_camera = Eigen::Vector3d::Zero();
};

struct FruitMatch {
  int matched = 0, false_fruit = 0;
  std::string report;  // the missed and the false ones, a line each
};

inline FruitMatch match_fruit(const std::vector<TrueFruit>& fruit,
                              const std::vector<Detection>& detections,
                              const std::vector<ObjectEstimate>& estimates) {
  FruitMatch match;
  std::vector<bool> used(detections.size(), false);
  std::ostringstream out;
  for (const TrueFruit& truth : fruit) {
    bool ok = false;
    for (std::size_t d = 0; d < detections.size() && !ok; ++d) {
      if (used[d] || detections[d].object_class != truth.object_class || !estimates[d].valid)
        continue;
      const Eigen::Vector3d error = estimates[d].centre_camera - truth.centre_camera;
      const Eigen::Vector3d ray = truth.centre_camera.normalized();
      const double along = std::abs(error.dot(ray));
      const double across = (error - error.dot(ray) * ray).norm();
      if (across < 0.02 && along < 0.03) used[d] = ok = true;
    }
    match.matched += ok;
    if (!ok)
      out << "missed " << truth.name << " at " << truth.centre_camera.transpose() << " (camera)\n";
  }
  for (std::size_t d = 0; d < detections.size(); ++d) {
    if (used[d] || detections[d].object_class == ObjectClass::basket) continue;
    ++match.false_fruit;
    out << "false " << detections[d].label << " " << detections[d].confidence << " at "
        << estimates[d].centre_camera.transpose() << " (camera)\n";
  }
  match.report = out.str();
  return match;
}

}  // namespace perception_test
