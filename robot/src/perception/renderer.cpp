// Ray-cast RGB-D rendering of tabletop scenes with a Kinect v1 sensor model.
#include "lookahead/robot/perception/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "lookahead/robot/perception/errors.hpp"
#include "lookahead/robot/perception/registration.hpp"
#include "normal_noise.hpp"

namespace lookahead::robot::perception {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kEpsilon = 1e-7;
constexpr double kFloorDrop = 0.75;   // floor below the table top
constexpr int kBananaSegments = 8;    // straight capsule pieces of the curved centre line
constexpr double kBasketBase = 0.004; // thickness of the basket's bottom

struct Ray {
  Eigen::Vector3d origin, direction;  // direction not normalised: t is camera depth
};

struct Hit {
  double t = kInfinity;
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
};

bool sphere_hit(const Ray& ray, const Eigen::Vector3d& centre, double radius, double t_max, Hit& hit) {
  const Eigen::Vector3d oc = ray.origin - centre;
  const double a = ray.direction.squaredNorm();
  const double b = oc.dot(ray.direction);
  const double c = oc.squaredNorm() - radius * radius;
  const double disc = b * b - a * c;
  if (disc < 0) return false;
  const double root = std::sqrt(disc);
  double t = (-b - root) / a;
  if (t <= kEpsilon) t = (-b + root) / a;
  if (t <= kEpsilon || t >= t_max || t >= hit.t) return false;
  hit.t = t;
  hit.normal = (ray.origin + t * ray.direction - centre) / radius;
  return true;
}

// Finite cylinder without caps around segment p + s * axis, s in [0, length].
bool cylinder_hit(const Ray& ray, const Eigen::Vector3d& p, const Eigen::Vector3d& axis, double length,
                  double radius, double t_max, Hit& hit) {
  const Eigen::Vector3d oc = ray.origin - p;
  const Eigen::Vector3d d_perp = ray.direction - ray.direction.dot(axis) * axis;
  const Eigen::Vector3d oc_perp = oc - oc.dot(axis) * axis;
  const double a = d_perp.squaredNorm();
  if (a < 1e-14) return false;
  const double b = oc_perp.dot(d_perp);
  const double c = oc_perp.squaredNorm() - radius * radius;
  const double disc = b * b - a * c;
  if (disc < 0) return false;
  const double root = std::sqrt(disc);
  for (double t : {(-b - root) / a, (-b + root) / a}) {
    if (t <= kEpsilon || t >= t_max || t >= hit.t) continue;
    const Eigen::Vector3d point = ray.origin + t * ray.direction;
    const double s = (point - p).dot(axis);
    if (s < 0 || s > length) continue;
    hit.t = t;
    hit.normal = (point - p - s * axis) / radius;
    return true;
  }
  return false;
}

// Geometry of one scene object or occluder in world coordinates, with a bounding sphere.
struct Shape {
  enum class Kind { sphere, banana, basket, box } kind = Kind::sphere;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 0, height = 0;
  std::vector<Eigen::Vector3d> joints;  // banana centre line
  Eigen::Matrix3d world_to_local = Eigen::Matrix3d::Identity();  // box
  Eigen::Vector3d half_size = Eigen::Vector3d::Zero();           // box
  Eigen::Vector3d bound_centre = Eigen::Vector3d::Zero();
  double bound_radius = 0;
  cv::Vec3b colour;

  bool intersect(const Ray& ray, double t_max, Hit& hit) const {
    switch (kind) {
      case Kind::sphere: return sphere_hit(ray, centre, radius, t_max, hit);
      case Kind::banana: {
        bool any = false;
        for (std::size_t i = 0; i < joints.size(); ++i) any |= sphere_hit(ray, joints[i], radius, t_max, hit);
        for (std::size_t i = 0; i + 1 < joints.size(); ++i) {
          const Eigen::Vector3d segment = joints[i + 1] - joints[i];
          const double length = segment.norm();
          any |= cylinder_hit(ray, joints[i], segment / length, length, radius, t_max, hit);
        }
        return any;
      }
      case Kind::basket: {
        // Open vertical cylinder: wall between bottom and top, and the bottom disc.
        // The bottom disc sits a base thickness above the resting plane so that it is not
        // coplanar with the table.
        const double bottom = centre.z() - height / 2 + kBasketBase, top = centre.z() + height / 2;
        bool any = false;
        const Eigen::Vector2d o = ray.origin.head<2>() - centre.head<2>();
        const Eigen::Vector2d d = ray.direction.head<2>();
        const double a = d.squaredNorm();
        if (a > 1e-14) {
          const double b = o.dot(d), c = o.squaredNorm() - radius * radius;
          const double disc = b * b - a * c;
          if (disc >= 0) {
            const double root = std::sqrt(disc);
            for (double t : {(-b - root) / a, (-b + root) / a}) {
              if (t <= kEpsilon || t >= t_max || t >= hit.t) continue;
              const double z = ray.origin.z() + t * ray.direction.z();
              if (z < bottom || z > top) continue;
              hit.t = t;
              const Eigen::Vector2d radial = (o + t * d) / radius;
              hit.normal = Eigen::Vector3d(radial.x(), radial.y(), 0);
              any = true;
              break;
            }
          }
        }
        if (std::abs(ray.direction.z()) > 1e-12) {
          const double t = (bottom - ray.origin.z()) / ray.direction.z();
          if (t > kEpsilon && t < t_max && t < hit.t) {
            const Eigen::Vector2d xy = o + t * d;
            if (xy.squaredNorm() <= radius * radius) {
              hit.t = t;
              hit.normal = Eigen::Vector3d::UnitZ();
              any = true;
            }
          }
        }
        return any;
      }
      case Kind::box: {
        const Eigen::Vector3d o = world_to_local * (ray.origin - centre);
        const Eigen::Vector3d d = world_to_local * ray.direction;
        double t_near = -kInfinity, t_far = kInfinity;
        int axis_near = 0;
        double sign_near = 1;
        for (int k = 0; k < 3; ++k) {
          if (std::abs(d[k]) < 1e-14) {
            if (std::abs(o[k]) > half_size[k]) return false;
            continue;
          }
          double t1 = (-half_size[k] - o[k]) / d[k], t2 = (half_size[k] - o[k]) / d[k];
          double sign = -1;
          if (t1 > t2) {
            std::swap(t1, t2);
            sign = 1;
          }
          if (t1 > t_near) {
            t_near = t1;
            axis_near = k;
            sign_near = sign;
          }
          t_far = std::min(t_far, t2);
        }
        if (t_near > t_far || t_near <= kEpsilon || t_near >= t_max || t_near >= hit.t) return false;
        hit.t = t_near;
        Eigen::Vector3d local_normal = Eigen::Vector3d::Zero();
        local_normal[axis_near] = sign_near;
        hit.normal = world_to_local.transpose() * local_normal;
        return true;
      }
    }
    return false;
  }

  // Whether the segment from `from` to `to` passes through the bounding sphere.
  bool segment_near(const Eigen::Vector3d& from, const Eigen::Vector3d& to) const {
    const Eigen::Vector3d d = to - from;
    const double s = std::clamp((bound_centre - from).dot(d) / d.squaredNorm(), 0.0, 1.0);
    return (from + s * d - bound_centre).squaredNorm() <= bound_radius * bound_radius;
  }
};

Shape make_shape(const SceneObject& object) {
  Shape shape;
  shape.colour = object.colour;
  shape.centre = object.centre;
  shape.radius = object.radius;
  switch (object.object_class) {
    case ObjectClass::apple:
      shape.kind = Shape::Kind::sphere;
      shape.bound_centre = object.centre;
      shape.bound_radius = object.radius;
      break;
    case ObjectClass::banana: {
      shape.kind = Shape::Kind::banana;
      // Centre line: an arc through the centre, bending towards the local +y side.
      const double half_angle = object.length / (2 * object.bend_radius);
      const Eigen::Matrix3d yaw = Eigen::AngleAxisd(object.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      for (int i = 0; i <= kBananaSegments; ++i) {
        const double phi = -half_angle + 2 * half_angle * i / kBananaSegments;
        const Eigen::Vector3d local(object.bend_radius * std::sin(phi),
                                    object.bend_radius * (1 - std::cos(phi)), 0);
        shape.joints.push_back(object.centre + yaw * local);
      }
      shape.bound_centre = object.centre;
      shape.bound_radius = object.length / 2 + object.radius;
      break;
    }
    case ObjectClass::basket:
      shape.kind = Shape::Kind::basket;
      shape.height = object.height;
      shape.bound_centre = object.centre;
      shape.bound_radius = std::hypot(object.radius, object.height / 2);
      break;
  }
  return shape;
}

Shape make_shape(const Occluder& occluder) {
  Shape shape;
  shape.kind = Shape::Kind::box;
  shape.colour = occluder.colour;
  shape.centre = occluder.centre;
  shape.half_size = occluder.size / 2;
  shape.world_to_local =
      Eigen::AngleAxisd(occluder.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix().transpose();
  shape.bound_centre = occluder.centre;
  shape.bound_radius = shape.half_size.norm();
  return shape;
}

// Every surface of the scene; ids: -1 background, 0 table, 1 floor, 2 + i shape i (objects
// first, then occluders).
struct World {
  std::vector<Shape> shapes;
  std::size_t object_count = 0;
  Table table;
};

World make_world(const Scene& scene) {
  World world;
  world.table = scene.table;
  for (const SceneObject& object : scene.objects) world.shapes.push_back(make_shape(object));
  for (const Occluder& occluder : scene.occluders) world.shapes.push_back(make_shape(occluder));
  world.object_count = scene.objects.size();
  return world;
}

// A shape's footprint in normalised image coordinates (x/z, y/z) of a camera at `pose`; rays
// outside it cannot hit the shape. `whole` when the bound reaches behind the camera.
struct Footprint {
  bool whole = false, empty = false;
  float x_min = 0, x_max = 0, y_min = 0, y_max = 0;
  bool contains(float x, float y) const {
    return whole || (!empty && x >= x_min && x <= x_max && y >= y_min && y <= y_max);
  }
};

Footprint footprint(const Shape& shape, const Eigen::Isometry3d& pose) {
  Footprint f;
  const Eigen::Vector3d c = pose.inverse() * shape.bound_centre;
  const double r = shape.bound_radius * 1.01 + 1e-4;
  if (c.z() + r <= 0) {
    f.empty = true;
    return f;
  }
  if (c.z() - r <= 1e-3) {
    f.whole = true;
    return f;
  }
  // The sphere lies inside its bounding cube; the cube's corners bound the projection.
  double x_min = kInfinity, x_max = -kInfinity, y_min = kInfinity, y_max = -kInfinity;
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d p = c + r * Eigen::Vector3d(corner & 1 ? 1 : -1, corner & 2 ? 1 : -1, corner & 4 ? 1 : -1);
    x_min = std::min(x_min, p.x() / p.z());
    x_max = std::max(x_max, p.x() / p.z());
    y_min = std::min(y_min, p.y() / p.z());
    y_max = std::max(y_max, p.y() / p.z());
  }
  f.x_min = float(x_min);
  f.x_max = float(x_max);
  f.y_min = float(y_min);
  f.y_max = float(y_max);
  return f;
}

struct PixelHit {
  double t = 0;  // 0 = nothing
  int surface = -1;
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
};

// Nearest surface along a ray; `footprints` cull shapes; `seen` (optional) gets, per object,
// whether the ray hits it at all.
PixelHit cast(const World& world, const Ray& ray, const std::vector<Footprint>& footprints, float rx,
              float ry, std::vector<std::uint8_t>* seen) {
  Hit best;
  int surface = -1;
  const double dz = ray.direction.z();
  if (dz < -1e-12) {
    const double t_table = (world.table.height - ray.origin.z()) / dz;
    const Eigen::Vector3d p = ray.origin + t_table * ray.direction;
    if (t_table > kEpsilon && ray.origin.z() > world.table.height && p.x() >= world.table.x_min &&
        p.x() <= world.table.x_max && p.y() >= world.table.y_min && p.y() <= world.table.y_max) {
      best.t = t_table;
      best.normal = Eigen::Vector3d::UnitZ();
      surface = 0;
    } else {
      const double t_floor = (world.table.height - kFloorDrop - ray.origin.z()) / dz;
      if (t_floor > kEpsilon) {
        best.t = t_floor;
        best.normal = Eigen::Vector3d::UnitZ();
        surface = 1;
      }
    }
  }
  for (std::size_t i = 0; i < world.shapes.size(); ++i) {
    if (!footprints[i].contains(rx, ry)) continue;
    if (seen && i < world.object_count) {
      Hit alone;
      if (world.shapes[i].intersect(ray, kInfinity, alone)) (*seen)[i] = 1;
      if (alone.t < best.t) {
        best = alone;
        surface = 2 + int(i);
      }
    } else if (world.shapes[i].intersect(ray, kInfinity, best)) {
      surface = 2 + int(i);
    }
  }
  PixelHit result;
  if (surface >= 0) {
    result.t = best.t;
    result.surface = surface;
    result.normal = best.normal;
  }
  return result;
}

// True when something lies strictly between `point` and `light`.
bool shadowed(const World& world, const Eigen::Vector3d& point, const Eigen::Vector3d& light) {
  const Ray ray{point, light - point};
  for (const Shape& shape : world.shapes) {
    if (!shape.segment_near(point, light)) continue;
    Hit hit;
    hit.t = 1.0;
    if (shape.intersect(ray, 1.0, hit) && hit.t > 1e-6) return true;
  }
  return false;
}

cv::Vec3b surface_colour(const World& world, int surface, const Eigen::Vector3d& point) {
  if (surface == 0) return world.table.colour_at(point.x(), point.y());
  if (surface == 1) return {95, 100, 105};
  return world.shapes[static_cast<std::size_t>(surface - 2)].colour;
}

struct CameraRays {
  Eigen::ArrayXf x, y;
  int width = 0, height = 0;
};

CameraRays camera_rays(const PinholeCamera& camera) {
  RgbdCalibration single;
  single.depth = camera;
  single.rgb = camera;
  single.registered = true;
  const DepthGeometry geometry(single);
  return {geometry.ray_x(), geometry.ray_y(), camera.width, camera.height};
}

void render_colour(const World& world, const CameraRays& rays, const Eigen::Isometry3d& pose,
                   const SensorModel& sensor, std::mt19937& rng, cv::Mat& colour) {
  std::vector<Footprint> footprints;
  for (const Shape& shape : world.shapes) footprints.push_back(footprint(shape, pose));
  const Eigen::Vector3d light = sensor.light_direction.normalized();
  NormalNoise noise(rng);
  const double sigma = sensor.colour_noise_sigma;
  const bool noisy = sigma > 0;
  colour.create(rays.height, rays.width, CV_8UC3);
  const Eigen::Matrix3d rotation = pose.linear();
  for (int v = 0; v < rays.height; ++v) {
    auto* row = colour.ptr<cv::Vec3b>(v);
    for (int u = 0; u < rays.width; ++u) {
      const Eigen::Index i = Eigen::Index(v) * rays.width + u;
      const Ray ray{pose.translation(), rotation * Eigen::Vector3d(rays.x[i], rays.y[i], 1.0)};
      const PixelHit hit = cast(world, ray, footprints, rays.x[i], rays.y[i], nullptr);
      double shade = 0.25;
      cv::Vec3b albedo{70, 70, 70};  // the room beyond the floor
      if (hit.surface >= 0) {
        Eigen::Vector3d normal = hit.normal;
        if (normal.dot(ray.direction) > 0) normal = -normal;  // inside of the basket
        shade = sensor.ambient + (1 - sensor.ambient) * std::max(0.0, normal.dot(light));
        albedo = surface_colour(world, hit.surface, ray.origin + hit.t * ray.direction);
      }
      cv::Vec3b pixel;
      for (int c = 0; c < 3; ++c) {
        const double value = albedo[c] * shade + (noisy ? sigma * noise() : 0.0);
        pixel[c] = cv::saturate_cast<std::uint8_t>(value);
      }
      row[u] = pixel;
    }
  }
}

}  // namespace

cv::Rect GroundTruthObject::visible_box() const {
  return visible_mask.empty() ? cv::Rect() : cv::boundingRect(visible_mask);
}

RenderedFrame render(const Scene& scene, const RgbdCalibration& calibration, const SensorModel& sensor) {
  calibration.validate();
  RenderedFrame out;
  out.calibration = calibration;
  out.calibration.camera_to_robot = scene.camera_to_robot;
  const World world = make_world(scene);
  std::mt19937 rng(scene.seed);

  const PinholeCamera& depth_camera = calibration.depth;
  const CameraRays rays = camera_rays(depth_camera);
  const Eigen::Isometry3d& pose = scene.camera_to_robot;
  std::vector<Footprint> footprints;
  for (const Shape& shape : world.shapes) footprints.push_back(footprint(shape, pose));

  const std::size_t n_objects = scene.objects.size();
  out.truth.resize(n_objects);
  for (std::size_t k = 0; k < n_objects; ++k) {
    GroundTruthObject& truth = out.truth[k];
    truth.scene_index = k;
    truth.object_class = scene.objects[k].object_class;
    truth.name = scene.objects[k].name;
    truth.centre_robot = scene.objects[k].centre;
    truth.centre_camera = pose.inverse() * scene.objects[k].centre;
    truth.visible_mask = cv::Mat(depth_camera.height, depth_camera.width, CV_8UC1, cv::Scalar(0));
    truth.full_mask = truth.visible_mask.clone();
  }

  cv::Mat depth(depth_camera.height, depth_camera.width, CV_16UC1, cv::Scalar(0));
  cv::Mat colour;
  if (calibration.registered) colour.create(depth_camera.height, depth_camera.width, CV_8UC3);
  const Eigen::Vector3d projector = pose * sensor.projector_offset;
  const Eigen::Vector3d light = sensor.light_direction.normalized();
  NormalNoise unit_noise(rng);
  const Eigen::Matrix3d rotation = pose.linear();
  std::vector<std::uint8_t> seen(n_objects);
  for (int v = 0; v < depth_camera.height; ++v) {
    for (int u = 0; u < depth_camera.width; ++u) {
      const Eigen::Index i = Eigen::Index(v) * depth_camera.width + u;
      const Ray ray{pose.translation(), rotation * Eigen::Vector3d(rays.x[i], rays.y[i], 1.0)};
      std::fill(seen.begin(), seen.end(), 0);
      const PixelHit hit = cast(world, ray, footprints, rays.x[i], rays.y[i], &seen);
      for (std::size_t k = 0; k < n_objects; ++k) {
        if (seen[k]) out.truth[k].full_mask.at<std::uint8_t>(v, u) = 255;
      }
      const int object = hit.surface - 2;
      if (object >= 0 && std::size_t(object) < n_objects) {
        out.truth[std::size_t(object)].visible_mask.at<std::uint8_t>(v, u) = 255;
      }
      if (calibration.registered) {
        double shade = 0.25;
        cv::Vec3b albedo{70, 70, 70};
        if (hit.surface >= 0) {
          Eigen::Vector3d normal = hit.normal;
          if (normal.dot(ray.direction) > 0) normal = -normal;
          shade = sensor.ambient + (1 - sensor.ambient) * std::max(0.0, normal.dot(light));
          albedo = surface_colour(world, hit.surface, ray.origin + hit.t * ray.direction);
        }
        cv::Vec3b pixel;
        for (int c = 0; c < 3; ++c) {
          pixel[c] = cv::saturate_cast<std::uint8_t>(albedo[c] * shade +
                                                     sensor.colour_noise_sigma * unit_noise());
        }
        colour.at<cv::Vec3b>(v, u) = pixel;
      }
      if (hit.surface < 0) continue;
      double z = hit.t;  // the ray's z component is 1 in the camera frame
      if (z < sensor.min_range_m || z > sensor.max_range_m) continue;
      if (sensor.projector_shadow) {
        Eigen::Vector3d normal = hit.normal;
        if (normal.dot(ray.direction) > 0) normal = -normal;
        const Eigen::Vector3d point = ray.origin + hit.t * ray.direction + 1e-5 * normal;
        if (shadowed(world, point, projector)) continue;
      }
      if (sensor.depth_noise) {
        const double sigma = 0.0012 + 0.0019 * (z - 0.4) * (z - 0.4);
        z += sigma * unit_noise();
      }
      const double units = std::round(z / calibration.depth_unit_m);
      if (units >= 1 && units <= 65535) depth.at<std::uint16_t>(v, u) = static_cast<std::uint16_t>(units);
    }
  }
  for (GroundTruthObject& truth : out.truth) {
    truth.visible_pixels = cv::countNonZero(truth.visible_mask);
    truth.full_pixels = cv::countNonZero(truth.full_mask);
  }
  if (!calibration.registered) {
    const Eigen::Isometry3d rgb_pose = pose * calibration.depth_to_rgb.inverse();
    render_colour(world, camera_rays(calibration.rgb), rgb_pose, sensor, rng, colour);
  }
  out.frame.colour = colour;
  out.frame.depth = depth;
  return out;
}

Visibility object_visibility(const Scene& scene, const PinholeCamera& camera, std::size_t index) {
  RgbdCalibration single;
  single.depth = camera;
  single.rgb = camera;
  return object_visibility(scene, DepthGeometry(single), index);
}

Visibility object_visibility(const Scene& scene, const DepthGeometry& geometry, std::size_t index) {
  if (index >= scene.objects.size()) {
    throw PerceptionError(PerceptionErrorKind::bad_value, "object index out of range");
  }
  const World world = make_world(scene);
  const CameraRays rays{geometry.ray_x(), geometry.ray_y(), geometry.width(), geometry.height()};
  const Eigen::Isometry3d& pose = scene.camera_to_robot;
  std::vector<Footprint> footprints;
  for (const Shape& shape : world.shapes) footprints.push_back(footprint(shape, pose));
  Visibility visibility;
  std::vector<std::uint8_t> seen(scene.objects.size());
  const Eigen::Matrix3d rotation = pose.linear();
  for (Eigen::Index i = 0; i < rays.x.size(); ++i) {
    if (!footprints[index].contains(rays.x[i], rays.y[i])) continue;
    const Ray ray{pose.translation(), rotation * Eigen::Vector3d(rays.x[i], rays.y[i], 1.0)};
    std::fill(seen.begin(), seen.end(), 0);
    const PixelHit hit = cast(world, ray, footprints, rays.x[i], rays.y[i], &seen);
    visibility.full_pixels += seen[index];
    visibility.visible_pixels += hit.surface == int(index) + 2;
  }
  return visibility;
}

std::string truth_to_json(const RenderedFrame& rendered) {
  nlohmann::json objects = nlohmann::json::array();
  for (const GroundTruthObject& truth : rendered.truth) {
    const cv::Rect box = truth.visible_box();
    objects.push_back({{"class", to_string(truth.object_class)},
                       {"name", truth.name},
                       {"centre_robot", {truth.centre_robot.x(), truth.centre_robot.y(), truth.centre_robot.z()}},
                       {"centre_camera", {truth.centre_camera.x(), truth.centre_camera.y(), truth.centre_camera.z()}},
                       {"visible_pixels", truth.visible_pixels},
                       {"full_pixels", truth.full_pixels},
                       {"visible_fraction", truth.visible_fraction()},
                       {"box", {box.x, box.y, box.width, box.height}}});
  }
  nlohmann::json root = {{"objects", objects}};
  return root.dump(2) + "\n";
}

}  // namespace lookahead::robot::perception
