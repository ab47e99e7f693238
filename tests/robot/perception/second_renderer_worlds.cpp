// Random worlds for the second renderer: camera, wall, wood, and fruit spread or in touching pairs.
#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "lookahead/robot/perception/scene.hpp"
#include "second_renderer.hpp"

namespace second_renderer {

namespace {

struct Sphere {
  Eigen::Vector3d centre;
  double radius;
};

// A body as spheres along its centre line, for gaps between bodies.
std::vector<Sphere> spheres_of(const Body& body) {
  if (body.object_class != ObjectClass::banana) return {{body.centre, body.radius}};
  std::vector<Sphere> out;
  const double half = body.length / (2 * body.bend);
  const Eigen::AngleAxisd yaw(body.yaw, Eigen::Vector3d::UnitZ());
  for (int i = 0; i <= 12; ++i) {
    const double s = -1.0 + i / 6.0, angle = s * half;
    const Eigen::Vector3d local(body.bend * std::sin(angle), body.bend * (1 - std::cos(angle)),
                                0.0);
    out.push_back({body.centre + yaw * local, body.radius * (1.0 - 0.35 * std::pow(s, 4))});
  }
  return out;
}

double gap(const Body& a, const Body& b) {
  if (a.object_class == ObjectClass::basket || b.object_class == ObjectClass::basket) {
    const Body& basket = a.object_class == ObjectClass::basket ? a : b;
    const Body& other = a.object_class == ObjectClass::basket ? b : a;
    double best = 1e9;
    for (const Sphere& s : spheres_of(other)) {
      best = std::min(best, (s.centre - basket.centre).head<2>().norm() - basket.radius - s.radius);
    }
    return best;
  }
  double best = 1e9;
  for (const Sphere& p : spheres_of(a)) {
    for (const Sphere& q : spheres_of(b))
      best = std::min(best, (p.centre - q.centre).norm() - p.radius - q.radius);
  }
  return best;
}

cv::Vec3b from_hsv(int hue, int saturation, int value) {
  cv::Mat pixel(1, 1, CV_8UC3, cv::Scalar(hue, saturation, value)), bgr;
  cv::cvtColor(pixel, bgr, cv::COLOR_HSV2BGR);
  return bgr.at<cv::Vec3b>(0, 0);
}

class WorldMaker {
 public:
  explicit WorldMaker(std::mt19937& rng) : rng_(rng) {}
  Eigen::Vector3d eye = Eigen::Vector3d::Zero();  // fruit stay beyond the sensor's minimum range
  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng_);
  }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }

  Body fruit(ObjectClass object_class, double table_height) {
    Body body;
    body.object_class = object_class;
    if (object_class == ObjectClass::apple) {
      body.radius = uniform(0.035, 0.045);
      const bool red = uniform(0, 1) < 0.6;
      const int hue = red ? (integer(0, 1) ? integer(0, 8) : integer(172, 179)) : integer(34, 50);
      const int saturation = integer(150, 230);
      body.colour = from_hsv(hue, saturation, integer(120, 210));
    } else {
      body.radius = uniform(0.018, 0.021);
      body.length = uniform(0.16, 0.21);
      body.bend = uniform(0.12, 0.22);
      const int hue = integer(22, 28);
      const int saturation = integer(160, 230);
      body.colour = from_hsv(hue, saturation, integer(190, 240));
    }
    body.yaw = uniform(-M_PI, M_PI);
    body.centre = {uniform(0.12, 0.50), uniform(-0.20, 0.20), table_height + body.radius};
    return body;
  }

  Body basket(double table_height) {
    Body body;
    body.object_class = ObjectClass::basket;
    body.radius = uniform(0.09, 0.11);
    body.height = uniform(0.08, 0.10);
    body.colour = from_hsv(integer(100, 115), integer(150, 220), integer(110, 190));
    body.centre = {uniform(0.15, 0.45), uniform(-0.22, 0.22), table_height + body.height / 2};
    return body;
  }

  // Moves `second` from `first` along `direction` (horizontal) until they are 1-5 mm apart.
  void place_against(const Body& first, Body& second, const Eigen::Vector3d& direction) {
    const double wanted = uniform(0.001, 0.005);
    const double z = second.centre.z();
    double low = 0.0, high = 0.4;
    for (int step = 0; step < 30; ++step) {
      const double middle = (low + high) / 2;
      second.centre = first.centre + middle * direction;
      second.centre.z() = z;
      (gap(first, second) < wanted ? low : high) = middle;
    }
    second.centre = first.centre + high * direction;
    second.centre.z() = z;
  }

  bool fits(const std::vector<Body>& bodies, const Body& body, double clearance) const {
    if (body.centre.x() < 0.10 || body.centre.x() > 0.52 || std::abs(body.centre.y()) > 0.24)
      return false;
    constexpr double kNearest = 0.62;  // the Kinect reads no depth nearer than 0.5 m
    if ((body.centre - eye).norm() < kNearest + body.bounding_radius()) return false;
    for (const Body& other : bodies) {
      if (gap(other, body) < clearance) return false;
    }
    return true;
  }

  std::vector<Body> touching_pair(Layout layout, double table_height) {
    const bool first_banana = layout != Layout::touching || uniform(0, 1) < 0.5;
    const bool second_banana = layout == Layout::bananas_side_by_side ||
                               (layout == Layout::touching && uniform(0, 1) < 0.5);
    Body first = fruit(first_banana ? ObjectClass::banana : ObjectClass::apple, table_height);
    Body second = fruit(second_banana ? ObjectClass::banana : ObjectClass::apple, table_height);
    double angle = uniform(-M_PI, M_PI);
    if (layout == Layout::bananas_side_by_side) {
      second.yaw = first.yaw + uniform(-0.15, 0.15);
      second.bend = first.bend;
      angle = first.yaw + M_PI / 2 + (uniform(0, 1) < 0.5 ? 0 : M_PI);
    } else if (layout == Layout::apple_against_banana) {
      angle = first.yaw + M_PI / 2 + uniform(-0.4, 0.4);  // the concave side
    }
    place_against(first, second, {std::cos(angle), std::sin(angle), 0});
    return {first, second};
  }

 private:
  std::mt19937& rng_;
};

}  // namespace

World random_world(std::mt19937& rng, Layout layout, int fruit, bool basket) {
  WorldMaker maker(rng);
  World world;
  world.seed = static_cast<unsigned>(rng());
  world.table_height = maker.uniform(-0.05, 0.05);
  world.x_max = maker.uniform(0.62, 0.72);
  world.wall_x = world.x_max + (maker.uniform(0, 1) < 0.4 ? 0.0 : maker.uniform(0.02, 0.25));
  static const cv::Vec3b walls[] = {
      {215, 222, 228}, {150, 212, 232}, {205, 190, 175}, {170, 195, 215}};
  world.wall_colour = walls[maker.integer(0, 3)];
  world.wood = {std::uint8_t(maker.integer(40, 70)), std::uint8_t(maker.integer(80, 110)),
                std::uint8_t(maker.integer(125, 165))};
  world.grain = {std::uint8_t(world.wood[0] / 2), std::uint8_t(world.wood[1] / 2),
                 std::uint8_t(world.wood[2] / 2)};
  const Eigen::Vector3d eye(maker.uniform(-0.35, -0.15), maker.uniform(-0.15, 0.15),
                            world.table_height + maker.uniform(0.45, 0.70));
  const Eigen::Vector3d target(maker.uniform(0.25, 0.40), maker.uniform(-0.08, 0.08),
                               world.table_height);
  world.camera_to_world = lookahead::robot::perception::look_at(eye, target);
  maker.eye = eye;
  for (int attempt = 0; attempt < 50 && layout != Layout::spread && world.bodies.empty();
       ++attempt) {
    std::vector<Body> pair = maker.touching_pair(layout, world.table_height);
    if (maker.fits({}, pair[0], 0.0) && maker.fits({}, pair[1], 0.0)) world.bodies = pair;
  }
  if (basket) {
    for (int attempt = 0; attempt < 200; ++attempt) {
      const Body body = maker.basket(world.table_height);
      if (maker.fits(world.bodies, body, 0.05)) {
        world.bodies.push_back(body);
        break;
      }
    }
  }
  int fruit_count = 0;
  for (const Body& body : world.bodies) fruit_count += body.object_class != ObjectClass::basket;
  for (int attempt = 0; attempt < 400 && fruit_count < fruit; ++attempt) {
    const Body body = maker.fruit(
        maker.uniform(0, 1) < 0.5 ? ObjectClass::apple : ObjectClass::banana, world.table_height);
    if (!maker.fits(world.bodies, body, 0.05)) continue;
    world.bodies.push_back(body);
    ++fruit_count;
  }
  return world;
}

}  // namespace second_renderer
