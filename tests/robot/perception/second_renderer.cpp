// The second renderer: sphere tracing, a structured-light depth model, a wall and a table slab.
#include "second_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/imgproc.hpp>

namespace second_renderer {

using lookahead::robot::perception::PinholeCamera;
using lookahead::robot::perception::RgbdCalibration;

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kSlabThickness = 0.04;
constexpr double kFloorBelow = 0.75;
constexpr double kBaseline = 0.075;        // projector to camera, metres
constexpr double kDisparityFocal = 580.0;  // the IR camera's focal length, pixels

double rounded_box(double a, double b) {  // distance from two slab distances
  return std::min(std::max(a, b), 0.0) + std::hypot(std::max(a, 0.0), std::max(b, 0.0));
}

// Banana centre line in its own frame: an arc through the origin, concave towards +y.
Eigen::Vector3d arc_point(const Body& body, double angle) {
  return {body.bend * std::sin(angle), body.bend * (1 - std::cos(angle)), 0.0};
}

double taper(double s) {
  return 1.0 - 0.35 * std::pow(s, 4);
}  // s = -1 .. 1 along the arc

Eigen::Vector3d to_local(const Body& body, const Eigen::Vector3d& point) {
  return Eigen::AngleAxisd(-body.yaw, Eigen::Vector3d::UnitZ()) * (point - body.centre);
}

double banana_distance(const Body& body, const Eigen::Vector3d& point) {
  const Eigen::Vector3d q = to_local(body, point);
  const double half = body.length / (2 * body.bend);
  const Eigen::Vector2d w(q.x(), q.y() - body.bend);
  const double angle = std::atan2(w.x(), -w.y());
  if (std::abs(angle) <= half) {
    const double along = std::hypot(w.norm() - body.bend, q.z());
    return along - body.radius * taper(angle / half);
  }
  const double end = angle > 0 ? half : -half;
  return (q - arc_point(body, end)).norm() - body.radius * taper(1.0);
}

double basket_distance(const Body& body, const Eigen::Vector3d& point) {
  const Eigen::Vector3d q = point - body.centre;
  const double radial = q.head<2>().norm();
  const double wall =
      rounded_box(std::abs(radial - body.radius) - 0.003, std::abs(q.z()) - body.height / 2);
  const double bottom =
      rounded_box(radial - body.radius, std::abs(q.z() + body.height / 2 - 0.003) - 0.003);
  return std::min(wall, bottom);
}

struct Hit {
  double t = kInfinity;
  int surface = -1;  // kTable, kTableSide, kWall, kFloor, or kBody + body index
  Eigen::Vector3d point = Eigen::Vector3d::Zero(), normal = Eigen::Vector3d::UnitZ();
};
constexpr int kTable = 0, kTableSide = 1, kWall = 2, kFloor = 3, kBody = 10;

void hit_table(const World& world, const Eigen::Vector3d& o, const Eigen::Vector3d& d, Hit& hit) {
  const Eigen::Vector3d low(world.x_min, world.y_min, world.table_height - kSlabThickness);
  const Eigen::Vector3d high(world.x_max, world.y_max, world.table_height);
  double enter = -kInfinity, leave = kInfinity;
  int axis = -1;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(d[k]) < 1e-12) {
      if (o[k] < low[k] || o[k] > high[k]) return;
      continue;
    }
    double a = (low[k] - o[k]) / d[k], b = (high[k] - o[k]) / d[k];
    if (a > b) std::swap(a, b);
    if (a > enter) enter = a, axis = k;
    leave = std::min(leave, b);
  }
  if (axis < 0 || enter > leave || enter <= 0 || enter >= hit.t) return;
  hit.t = enter;
  hit.surface = axis == 2 ? kTable : kTableSide;
  hit.normal = Eigen::Vector3d::Zero();
  hit.normal[axis] = d[axis] > 0 ? -1 : 1;
}

void hit_environment(const World& world, const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                     Hit& hit) {
  const double floor_z = world.table_height - kFloorBelow;
  if (d.z() < 0) {
    const double t = (floor_z - o.z()) / d.z();
    if (t > 0 && t < hit.t) hit.t = t, hit.surface = kFloor, hit.normal = Eigen::Vector3d::UnitZ();
  }
  if (d.x() > 0) {
    const double t = (world.wall_x - o.x()) / d.x();
    if (t > 0 && t < hit.t && o.z() + t * d.z() >= floor_z) {
      hit.t = t, hit.surface = kWall, hit.normal = -Eigen::Vector3d::UnitX();
    }
  }
  hit_table(world, o, d, hit);
}

void hit_bodies(const World& world, const Eigen::Vector3d& o, const Eigen::Vector3d& d, Hit& hit) {
  for (std::size_t k = 0; k < world.bodies.size(); ++k) {
    const Body& body = world.bodies[k];
    const Eigen::Vector3d to_centre = body.centre - o;
    const double along = to_centre.dot(d), bound = body.bounding_radius();
    const double miss = to_centre.squaredNorm() - along * along;
    if (miss > bound * bound) continue;
    const double half = std::sqrt(bound * bound - miss);
    double t = std::max(0.0, along - half);
    const double end = std::min(hit.t, along + half);
    for (int step = 0; step < 160 && t < end; ++step) {
      const double s = body.distance(o + t * d);
      if (s < 1e-4) {
        hit.t = t, hit.surface = kBody + int(k);
        break;
      }
      t += std::max(0.8 * s, 5e-5);
    }
  }
}

Hit trace(const World& world, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  Hit hit;
  hit_environment(world, o, d, hit);
  hit_bodies(world, o, d, hit);
  hit.point = o + hit.t * d;
  if (hit.surface >= kBody) {
    const Body& body = world.bodies[std::size_t(hit.surface - kBody)];
    const double e = 1e-4;
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d step = Eigen::Vector3d::Zero();
      step[k] = e;
      hit.normal[k] = body.distance(hit.point + step) - body.distance(hit.point - step);
    }
    hit.normal.normalize();
  }
  return hit;
}

bool blocked(const World& world, const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  const Eigen::Vector3d d = (to - from).normalized();
  Hit hit;
  hit.t = (to - from).norm() - 0.004;
  hit_table(world, from, d, hit);
  hit_bodies(world, from, d, hit);
  return hit.surface >= 0;
}

cv::Vec3d wood_albedo(const World& world, double x, double y) {
  const double phase =
      std::hypot(x - 1.9, 0.35 * (y + 1.1)) / 0.011 + 0.9 * std::sin(8.0 * y + 2.5 * x);
  const double line = std::pow(0.5 + 0.5 * std::sin(2 * M_PI * phase), 4);
  const double light = 1.0 + 0.07 * std::sin(21 * x) * std::sin(15 * y);
  cv::Vec3d out;
  for (int c = 0; c < 3; ++c)
    out[c] = light * ((1 - 0.8 * line) * world.wood[c] + 0.8 * line * world.grain[c]);
  return out;
}

cv::Vec3d albedo(const World& world, const Hit& hit) {
  switch (hit.surface) {
    case kTable:
      return wood_albedo(world, hit.point.x(), hit.point.y());
    case kTableSide:
      return 0.7 * wood_albedo(world, hit.point.y(), hit.point.z());
    case kWall:
      return cv::Vec3d(world.wall_colour[0], world.wall_colour[1], world.wall_colour[2]);
    case kFloor:
      return cv::Vec3d(world.floor_colour[0], world.floor_colour[1], world.floor_colour[2]);
    default:
      break;
  }
  const Body& body = world.bodies[std::size_t(hit.surface - kBody)];
  cv::Vec3d colour(body.colour[0], body.colour[1], body.colour[2]);
  if (body.object_class == ObjectClass::banana) {
    // Brown-green tips over the last tenth of the length.
    const Eigen::Vector3d q = to_local(body, hit.point);
    const double s =
        std::abs(std::atan2(q.x(), body.bend - q.y())) / (body.length / (2 * body.bend));
    const double tip = std::clamp((s - 0.88) / 0.12, 0.0, 1.0);
    colour = (1 - tip) * colour + tip * cv::Vec3d(35, 80, 95);
  }
  return colour;
}

cv::Vec3d shade(const World& world, const Hit& hit, const Eigen::Vector3d& view) {
  const Eigen::Vector3d light = Eigen::Vector3d(-0.4, 0.3, 1.0).normalized();
  double diffuse = std::max(0.0, hit.normal.dot(light));
  if (diffuse > 0 && hit.surface < kBody &&
      blocked(world, hit.point + 1e-3 * hit.normal, hit.point + 3.0 * light)) {
    diffuse = 0;  // in a fruit's shadow
  }
  cv::Vec3d colour = albedo(world, hit) * (0.42 + 0.58 * diffuse);
  if (hit.surface >= kBody) {
    const Eigen::Vector3d mirrored = 2 * hit.normal.dot(light) * hit.normal - light;
    const double highlight = 70.0 * std::pow(std::max(0.0, mirrored.dot(-view)), 30);
    colour += cv::Vec3d(highlight, highlight, highlight);
  }
  return colour;
}

// Silhouettes of a structured-light sensor: readings next to a depth step drop out or mix
// the near and the far surface.
void spoil_silhouettes(cv::Mat& depth, std::mt19937& rng) {
  const cv::Mat clean = depth.clone();
  std::uniform_real_distribution<double> unit(0, 1);
  for (int v = 1; v + 1 < depth.rows; ++v) {
    for (int u = 1; u + 1 < depth.cols; ++u) {
      const int z = clean.at<std::uint16_t>(v, u);
      if (z == 0) continue;
      int far = z;
      for (auto [du, dv] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
        far = std::max(far, int(clean.at<std::uint16_t>(v + dv, u + du)));
      }
      if (far - z < 30) continue;
      const double draw = unit(rng);
      if (draw < 0.35)
        depth.at<std::uint16_t>(v, u) = 0;
      else if (draw < 0.5)
        depth.at<std::uint16_t>(v, u) = std::uint16_t((z + far) / 2);
    }
  }
}

std::uint16_t structured_light_depth(double z, std::mt19937& rng) {
  if (z < 0.5 || z > 4.0) return 0;
  std::normal_distribution<double> noise(0.0, 0.06);
  const double eighths = std::round(8.0 * (kBaseline * kDisparityFocal / z + noise(rng)));
  return std::uint16_t(std::lround(1000.0 * kBaseline * kDisparityFocal * 8.0 / eighths));
}

}  // namespace

double Body::distance(const Eigen::Vector3d& point) const {
  switch (object_class) {
    case ObjectClass::apple:
      return (point - centre).norm() - radius;
    case ObjectClass::banana:
      return banana_distance(*this, point);
    case ObjectClass::basket:
      return basket_distance(*this, point);
  }
  return kInfinity;
}

double Body::bounding_radius() const {
  switch (object_class) {
    case ObjectClass::apple:
      return radius + 0.002;
    case ObjectClass::banana:
      return length / 2 + radius + 0.01;
    case ObjectClass::basket:
      return std::hypot(radius, height / 2) + 0.01;
  }
  return 0;
}

RgbdCalibration kinect_colour_calibration() {
  RgbdCalibration calibration;
  PinholeCamera camera;
  camera.fx = 594.21, camera.fy = 591.04, camera.cx = 339.31, camera.cy = 242.74;
  calibration.depth = camera;
  calibration.rgb = camera;
  calibration.registered = true;
  return calibration;
}

Frame render(const World& world) {
  Frame out;
  out.calibration = kinect_colour_calibration();
  out.calibration.camera_to_robot = world.camera_to_world;
  const PinholeCamera& camera = out.calibration.depth;
  std::mt19937 rng(world.seed);
  std::normal_distribution<double> colour_noise(0.0, 3.0);
  std::uniform_real_distribution<double> unit(0, 1);
  const Eigen::Matrix3d rotation = world.camera_to_world.linear();
  const Eigen::Vector3d eye = world.camera_to_world.translation();
  const Eigen::Vector3d projector = eye - 0.075 * rotation.col(0);
  cv::Mat depth(camera.height, camera.width, CV_16UC1, cv::Scalar(0));
  cv::Mat colour(camera.height, camera.width, CV_8UC3);
  for (int v = 0; v < camera.height; ++v) {
    for (int u = 0; u < camera.width; ++u) {
      const Eigen::Vector3d ray_camera((u - camera.cx) / camera.fx, (v - camera.cy) / camera.fy,
                                       1.0);
      const Eigen::Vector3d d = (rotation * ray_camera).normalized();
      const Hit hit = trace(world, eye, d);
      cv::Vec3d c(30, 30, 30);
      if (hit.surface >= 0) {
        c = shade(world, hit, d);
        const double z = hit.t / ray_camera.norm();
        const bool lit = !blocked(world, projector, hit.point + 2e-3 * hit.normal);
        if (lit && unit(rng) > 0.003)
          depth.at<std::uint16_t>(v, u) = structured_light_depth(z, rng);
      }
      cv::Vec3b& pixel = colour.at<cv::Vec3b>(v, u);
      for (int k = 0; k < 3; ++k)
        pixel[k] = cv::saturate_cast<std::uint8_t>(c[k] + colour_noise(rng));
    }
  }
  spoil_silhouettes(depth, rng);
  cv::GaussianBlur(colour, colour, cv::Size(3, 3), 0.8);
  // Registration one pixel off: the colour lands one column to the right of its depth.
  const cv::Mat shift = (cv::Mat_<double>(2, 3) << 1, 0, 1, 0, 1, 0);
  cv::warpAffine(colour, out.frame.colour, shift, colour.size(), cv::INTER_NEAREST,
                 cv::BORDER_REPLICATE);
  out.frame.depth = depth;
  const Eigen::Isometry3d world_to_camera = world.camera_to_world.inverse();
  for (const Body& body : world.bodies) out.centre_camera.push_back(world_to_camera * body.centre);
  return out;
}

}  // namespace second_renderer
