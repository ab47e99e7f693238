// Scene descriptions: building in code, JSON files and random tabletop scenes.
#include "lookahead/robot/perception/scene.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "json_util.hpp"
#include "lookahead/robot/perception/errors.hpp"

namespace lookahead::robot::perception {

namespace {

using nlohmann::json;

std::string next_name(const Scene& scene, ObjectClass object_class) {
  int count = 0;
  for (const SceneObject& object : scene.objects) count += object.object_class == object_class;
  return std::string(to_string(object_class)) + std::to_string(count + 1);
}

// Height of an object's centre above the table top when it rests on it.
double resting_height(const SceneObject& object) {
  return object.object_class == ObjectClass::basket ? object.height / 2 : object.radius;
}

cv::Vec3b parse_colour(const json& node, const std::string& origin, const std::string& where) {
  const auto values = detail::numbers(node, origin, where);
  if (values.size() != 3) {
    throw PerceptionError(PerceptionErrorKind::bad_file, "\"" + where + "\" needs [b, g, r]",
                          origin);
  }
  cv::Vec3b colour;
  for (int i = 0; i < 3; ++i) {
    if (values[static_cast<std::size_t>(i)] < 0 || values[static_cast<std::size_t>(i)] > 255) {
      throw PerceptionError(PerceptionErrorKind::bad_file, "\"" + where + "\" values are 0-255",
                            origin);
    }
    colour[i] = static_cast<std::uint8_t>(values[static_cast<std::size_t>(i)]);
  }
  return colour;
}

Eigen::Vector3d parse_vector3(const json& node, const std::string& origin,
                              const std::string& where) {
  const auto values = detail::numbers(node, origin, where);
  if (values.size() != 3) {
    throw PerceptionError(PerceptionErrorKind::bad_file, "\"" + where + "\" needs 3 numbers",
                          origin);
  }
  return {values[0], values[1], values[2]};
}

void require_positive(double value, const std::string& what, const std::string& origin) {
  if (!(value > 0)) {
    throw PerceptionError(PerceptionErrorKind::bad_file, "\"" + what + "\" must be positive",
                          origin);
  }
}

cv::Vec3b hsv_to_bgr(int hue, int saturation, int value) {
  cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar(hue, saturation, value)), bgr;
  cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
  return bgr.at<cv::Vec3b>(0, 0);
}

}  // namespace

SceneObject& Scene::add_apple(double x, double y, double radius, cv::Vec3b colour) {
  SceneObject object;
  object.object_class = ObjectClass::apple;
  object.radius = radius;
  object.centre = {x, y, table.height + radius};
  object.colour = colour;
  object.name = next_name(*this, object.object_class);
  objects.push_back(object);
  return objects.back();
}

SceneObject& Scene::add_banana(double x, double y, double yaw, cv::Vec3b colour) {
  SceneObject object;
  object.object_class = ObjectClass::banana;
  object.radius = 0.018;
  object.yaw = yaw;
  object.centre = {x, y, table.height + object.radius};
  object.colour = colour;
  object.name = next_name(*this, object.object_class);
  objects.push_back(object);
  return objects.back();
}

SceneObject& Scene::add_basket(double x, double y, double radius, double height, cv::Vec3b colour) {
  SceneObject object;
  object.object_class = ObjectClass::basket;
  object.radius = radius;
  object.height = height;
  object.centre = {x, y, table.height + height / 2};
  object.colour = colour;
  object.name = next_name(*this, object.object_class);
  objects.push_back(object);
  return objects.back();
}

Eigen::Isometry3d look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
  const Eigen::Vector3d forward = (target - eye).normalized();
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  if (std::abs(forward.dot(up)) > 0.999) up = Eigen::Vector3d::UnitY();
  const Eigen::Vector3d right = forward.cross(up).normalized();
  const Eigen::Vector3d down = forward.cross(right);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear().col(0) = right;
  pose.linear().col(1) = down;
  pose.linear().col(2) = forward;
  pose.translation() = eye;
  return pose;
}

namespace {

void parse_table(const json& table, const std::string& origin, Table& out) {
  if (table.contains("height")) out.height = detail::number(table, "height", origin, "table.");
  if (table.contains("x")) {
    const auto x = detail::numbers(table.at("x"), origin, "table.x");
    if (x.size() != 2 || !(x[0] < x[1]))
      throw PerceptionError(PerceptionErrorKind::bad_file, "\"table.x\" is [min, max]", origin);
    out.x_min = x[0];
    out.x_max = x[1];
  }
  if (table.contains("y")) {
    const auto y = detail::numbers(table.at("y"), origin, "table.y");
    if (y.size() != 2 || !(y[0] < y[1]))
      throw PerceptionError(PerceptionErrorKind::bad_file, "\"table.y\" is [min, max]", origin);
    out.y_min = y[0];
    out.y_max = y[1];
  }
  if (table.contains("colour")) out.colour = parse_colour(table.at("colour"), origin, "table.colour");
  if (table.contains("grain_colour"))
    out.grain_colour = parse_colour(table.at("grain_colour"), origin, "table.grain_colour");
  if (table.contains("texture")) {
    const std::string texture = table.at("texture").is_string() ? table.at("texture").get<std::string>() : "";
    if (texture == "wood") {
      out.texture = TableTexture::wood;
    } else if (texture != "plain") {
      throw PerceptionError(PerceptionErrorKind::bad_file, "\"table.texture\" is \"plain\" or \"wood\"", origin);
    }
  }
}

Eigen::Isometry3d parse_camera_pose(const json& camera, const std::string& origin) {
  if (camera.contains("camera_to_robot")) {
    return detail::rigid_transform(camera.at("camera_to_robot"), origin, "camera.camera_to_robot");
  }
  if (!camera.contains("eye") || !camera.contains("target")) {
    throw PerceptionError(PerceptionErrorKind::bad_file,
                          "\"camera\" needs \"eye\" and \"target\", or \"camera_to_robot\"", origin);
  }
  const Eigen::Vector3d eye = parse_vector3(camera.at("eye"), origin, "camera.eye");
  const Eigen::Vector3d target = parse_vector3(camera.at("target"), origin, "camera.target");
  if ((target - eye).norm() < 1e-6) {
    throw PerceptionError(PerceptionErrorKind::bad_file, "camera eye and target coincide", origin);
  }
  return look_at(eye, target);
}

SceneObject parse_object(const json& node, std::size_t i, const Scene& scene,
                         const std::string& origin) {
  const std::string where = "objects[" + std::to_string(i) + "].";
  if (!node.is_object() || !node.contains("class") || !node.at("class").is_string()) {
    throw PerceptionError(PerceptionErrorKind::bad_file, "missing \"" + where + "class\"", origin);
  }
  const auto object_class = object_class_from_string(node.at("class").get<std::string>());
  if (!object_class) {
    throw PerceptionError(PerceptionErrorKind::bad_file,
                          "unknown class \"" + node.at("class").get<std::string>() +
                              "\" (apple, banana, basket)",
                          origin);
  }
  SceneObject object;
  object.object_class = *object_class;
  if (*object_class == ObjectClass::banana) {
    object.radius = 0.018;
    object.colour = {40, 215, 240};
  } else if (*object_class == ObjectClass::basket) {
    object.radius = 0.12;
    object.colour = {170, 90, 30};
  }
  if (node.contains("radius")) object.radius = detail::number(node, "radius", origin, where);
  if (node.contains("length")) object.length = detail::number(node, "length", origin, where);
  if (node.contains("bend_radius"))
    object.bend_radius = detail::number(node, "bend_radius", origin, where);
  if (node.contains("height")) object.height = detail::number(node, "height", origin, where);
  if (node.contains("yaw")) object.yaw = detail::number(node, "yaw", origin, where);
  if (node.contains("colour")) object.colour = parse_colour(node.at("colour"), origin, where + "colour");
  require_positive(object.radius, where + "radius", origin);
  require_positive(object.length, where + "length", origin);
  require_positive(object.bend_radius, where + "bend_radius", origin);
  require_positive(object.height, where + "height", origin);
  if (!node.contains("position")) {
    throw PerceptionError(PerceptionErrorKind::bad_file, "missing \"" + where + "position\"", origin);
  }
  const auto position = detail::numbers(node.at("position"), origin, where + "position");
  if (position.size() == 2) {
    object.centre = {position[0], position[1], scene.table.height + resting_height(object)};
  } else if (position.size() == 3) {
    object.centre = {position[0], position[1], position[2]};
  } else {
    throw PerceptionError(PerceptionErrorKind::bad_file,
                          "\"" + where + "position\" needs 2 or 3 numbers", origin);
  }
  object.name = node.contains("name") && node.at("name").is_string()
                    ? node.at("name").get<std::string>()
                    : next_name(scene, object.object_class);
  return object;
}

Occluder parse_occluder(const json& node, std::size_t i, const std::string& origin) {
  const std::string where = "occluders[" + std::to_string(i) + "].";
  Occluder occluder;
  if (!node.is_object() || !node.contains("centre") || !node.contains("size")) {
    throw PerceptionError(PerceptionErrorKind::bad_file,
                          "\"" + where + "\" needs \"centre\" and \"size\"", origin);
  }
  occluder.centre = parse_vector3(node.at("centre"), origin, where + "centre");
  occluder.size = parse_vector3(node.at("size"), origin, where + "size");
  if (!(occluder.size.minCoeff() > 0)) {
    throw PerceptionError(PerceptionErrorKind::bad_file, "\"" + where + "size\" must be positive",
                          origin);
  }
  if (node.contains("yaw")) occluder.yaw = detail::number(node, "yaw", origin, where);
  if (node.contains("colour")) occluder.colour = parse_colour(node.at("colour"), origin, where + "colour");
  return occluder;
}

}  // namespace

Scene parse_scene(const std::string& json_text, const std::string& origin) {
  const json root = detail::parse_json(json_text, origin);
  if (!root.is_object()) {
    throw PerceptionError(PerceptionErrorKind::bad_file, "a scene file is a JSON object", origin);
  }
  Scene scene;
  if (root.contains("seed")) scene.seed = static_cast<unsigned>(detail::integer(root, "seed", origin, ""));
  if (root.contains("table")) parse_table(root.at("table"), origin, scene.table);
  if (!root.contains("camera")) {
    throw PerceptionError(PerceptionErrorKind::bad_file, "missing \"camera\"", origin);
  }
  scene.camera_to_robot = parse_camera_pose(root.at("camera"), origin);
  if (root.contains("objects")) {
    const json& objects = root.at("objects");
    if (!objects.is_array()) {
      throw PerceptionError(PerceptionErrorKind::bad_file, "\"objects\" must be an array", origin);
    }
    for (std::size_t i = 0; i < objects.size(); ++i) {
      scene.objects.push_back(parse_object(objects[i], i, scene, origin));
    }
  }
  if (root.contains("occluders")) {
    const json& occluders = root.at("occluders");
    if (!occluders.is_array()) {
      throw PerceptionError(PerceptionErrorKind::bad_file, "\"occluders\" must be an array", origin);
    }
    for (std::size_t i = 0; i < occluders.size(); ++i) {
      scene.occluders.push_back(parse_occluder(occluders[i], i, origin));
    }
  }
  return scene;
}

Scene load_scene(const std::string& path) { return parse_scene(detail::read_text_file(path), path); }

cv::Vec3b random_fruit_colour(ObjectClass object_class, std::mt19937& rng) {
  auto uniform = [&rng](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  // One statement a draw, so that every compiler draws in one order: value, saturation, hue
  // (the order of the scenes whose seeds the benchmarks and tests name).
  auto hsv = [&](int hue_lo, int hue_hi, int saturation_lo, int saturation_hi, int value_lo,
                 int value_hi) {
    const int value = uniform(value_lo, value_hi);
    const int saturation = uniform(saturation_lo, saturation_hi);
    const int hue = uniform(hue_lo, hue_hi);
    return hsv_to_bgr(hue, saturation, value);
  };
  switch (object_class) {
    case ObjectClass::apple:
      if (std::uniform_real_distribution<double>(0, 1)(rng) < 0.65) {
        // Red apples: crimson to orange-red (hue wraps around 0), hue drawn first.
        int hue = uniform(-9, 8);
        if (hue < 0) hue += 180;
        const int value = uniform(110, 215);
        const int saturation = uniform(150, 235);
        return hsv_to_bgr(hue, saturation, value);
      }
      // Green apples: Granny Smith to yellow-green.
      return hsv(36, 55, 120, 215, 130, 215);
    case ObjectClass::banana:
      // Ripe to slightly green-tinged yellow.
      return hsv(21, 30, 150, 235, 180, 245);
    case ObjectClass::basket:
      return hsv(102, 118, 150, 230, 110, 200);
  }
  return {128, 128, 128};
}

Scene make_random_scene(const RandomSceneOptions& options, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto between = [&](double lo, double hi) { return lo + (hi - lo) * unit(rng); };
  auto count = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, std::max(lo, hi))(rng); };

  Scene scene;
  scene.seed = static_cast<unsigned>(rng());
  const double middle_y = between(-0.1, 0.1);  // y before x, as for every published seed
  const double middle_x = between(-0.1, 0.1);
  const Eigen::Vector3d middle(middle_x, middle_y, scene.table.height);

  std::vector<SceneObject> wanted;
  auto make = [&](ObjectClass object_class) {
    SceneObject object;
    object.object_class = object_class;
    if (object_class == ObjectClass::apple) {
      object.radius = between(0.035, 0.045);
    } else if (object_class == ObjectClass::banana) {
      object.radius = between(0.016, 0.02);
      object.length = between(0.16, 0.2);
      object.bend_radius = between(0.12, 0.2);
    } else {
      object.radius = between(0.10, 0.13);
      object.height = between(0.07, 0.11);
    }
    object.yaw = between(-M_PI, M_PI);
    object.colour = options.vary_colours ? random_fruit_colour(object_class, rng)
                                         : (object_class == ObjectClass::apple    ? cv::Vec3b{40, 40, 200}
                                            : object_class == ObjectClass::banana ? cv::Vec3b{40, 215, 240}
                                                                                  : cv::Vec3b{170, 90, 30});
    wanted.push_back(object);
  };
  if (unit(rng) < options.basket_probability) make(ObjectClass::basket);
  for (int i = count(options.min_apples, options.max_apples); i > 0; --i) make(ObjectClass::apple);
  for (int i = count(options.min_bananas, options.max_bananas); i > 0; --i) make(ObjectClass::banana);

  auto footprint = [](const SceneObject& object) {
    return object.object_class == ObjectClass::banana ? object.length / 2 + object.radius
                                                      : object.radius;
  };
  std::vector<std::pair<Eigen::Vector2d, double>> placed;
  for (SceneObject& object : wanted) {
    const double r = footprint(object);
    // The placement disc grows slowly while it is too crowded.
    for (int attempt = 0; attempt < 400; ++attempt) {
      const double angle = between(-M_PI, M_PI);
      const double distance = options.spread * (1.0 + attempt / 100.0) * std::sqrt(unit(rng));
      const Eigen::Vector2d xy = middle.head<2>() + distance * Eigen::Vector2d(std::cos(angle), std::sin(angle));
      bool free = true;
      for (const auto& [other, other_r] : placed) {
        free = free && (xy - other).norm() >= r + other_r + options.min_gap;
      }
      if (!free) continue;
      placed.emplace_back(xy, r);
      object.centre = {xy.x(), xy.y(), scene.table.height + resting_height(object)};
      object.name = next_name(scene, object.object_class);
      scene.objects.push_back(object);
      break;
    }
  }
  const double distance = between(options.min_distance, options.max_distance);
  const double elevation = between(options.min_elevation, options.max_elevation);
  const double azimuth = between(-M_PI, M_PI);
  const Eigen::Vector3d eye =
      middle + distance * Eigen::Vector3d(std::cos(elevation) * std::cos(azimuth),
                                          std::cos(elevation) * std::sin(azimuth), std::sin(elevation));
  scene.camera_to_robot = look_at(eye, middle);
  return scene;
}

}  // namespace lookahead::robot::perception
