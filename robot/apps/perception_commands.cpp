// `robot perceive` and `robot render`: thin front ends of the perception library. Exit codes
// are Fast Downward's where the meaning exists (the table is in robot_main.cpp and the README):
// 0 ok, 2 bad command line or option value, 31 input error (unreadable or malformed input
// files, model files that do not fit together, an output file that cannot be written; the
// kind is in the message), 34 a feature missing from this build (unsupported).
#include <boost/program_options.hpp>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "command_registry.hpp"
#include "lookahead/robot/perception/annotate.hpp"
#include "lookahead/robot/perception/camera.hpp"
#include "lookahead/robot/perception/color_detector.hpp"
#include "lookahead/robot/perception/errors.hpp"
#include "lookahead/robot/perception/frame.hpp"
#include "lookahead/robot/perception/localiser.hpp"
#include "lookahead/robot/perception/registration.hpp"
#include "lookahead/robot/perception/renderer.hpp"
#include "lookahead/robot/perception/report.hpp"
#include "lookahead/robot/perception/tabletop_detector.hpp"
#include "lookahead/robot/perception/yolo_detector.hpp"
#include "lookahead/support/output_file.hpp"
#include "usage_error.hpp"

namespace po = boost::program_options;
namespace perception = lookahead::robot::perception;

namespace {

using lookahead::robot::app::kExitUsage;
constexpr int kExitInput = 31;
constexpr int kExitUnsupported = 34;

int exit_code_for(const perception::PerceptionError& error) {
  switch (error.kind()) {
    case perception::PerceptionErrorKind::unavailable: return kExitUnsupported;
    case perception::PerceptionErrorKind::bad_value: return kExitUsage;
    default: return kExitInput;
  }
}

// Parses `args` into `values`; returns an exit code when the command should stop (help or a
// usage error), or -1 to go on.
int parse(const std::string& name, const std::string& usage, const po::options_description& options,
          const std::vector<std::string>& args, po::variables_map& values) {
  try {
    po::store(po::command_line_parser(args).options(options).run(), values);
    if (values.count("help")) {
      std::cout << "usage: robot " << name << " " << usage << "\n\n" << options;
      return 0;
    }
    po::notify(values);
  } catch (const po::error& error) {
    std::cerr << "robot " << name << ": " << error.what() << "\n" << "usage: robot " << name << " " << usage << "\n";
    return kExitUsage;
  }
  return -1;
}

void write_image(const std::string& path, const cv::Mat& image) {
  perception::write_image_file(path, image);
}

int run_perceive(const std::vector<std::string>& args) {
  po::options_description options("options");
  std::string rgb, depth, camera, detector_name, cfg, weights, names, annotated, ply;
  float threshold = 0.15f;
  options.add_options()("help,h", "this help")
      ("rgb", po::value(&rgb)->required(), "colour image (PNG/JPEG)")
      ("depth", po::value(&depth)->required(), "16-bit depth PNG (calibration units, 0 = none)")
      ("camera", po::value(&camera), "camera JSON file (default: Kinect v1 registered)")
      ("detector", po::value(&detector_name)->default_value("tabletop"),
       "tabletop (objects above the support plane, shape + colour) | color | yolo (boxes kept only on tabletop objects)")
      ("cfg", po::value(&cfg), "YOLO darknet .cfg")
      ("weights", po::value(&weights), "YOLO darknet .weights")
      ("names", po::value(&names), "YOLO class names file")
      ("threshold", po::value(&threshold)->default_value(0.15f), "YOLO confidence threshold")
      ("annotated", po::value(&annotated), "write an annotated image here")
      ("ply", po::value(&ply), "write the coloured point cloud (depth-camera frame) here");
  po::variables_map values;
  const int stop = parse("perceive", "--rgb FILE --depth FILE [options]", options, args, values);
  if (stop >= 0) return stop;
  try {
    const perception::RgbdCalibration calibration =
        camera.empty() ? perception::kinect_v1_registered() : perception::load_calibration(camera);
    perception::RgbdFrame frame = perception::load_frame(rgb, depth);
    const perception::Localiser localiser(calibration);
    frame.colour = localiser.geometry().register_colour(frame.colour, frame.depth);
    const perception::TabletopDetector tabletop(calibration);
    const perception::TabletopAnalysis analysis = tabletop.analyse(frame);
    std::vector<perception::Detection> detections;
    perception::ReportNotes notes;
    notes.robot_frame_known = !calibration.camera_to_robot.isApprox(Eigen::Isometry3d::Identity());
    notes.camera_to_robot = calibration.camera_to_robot;
    if (detector_name == "tabletop") {
      detections = analysis.detections;
      notes.support_plane_checked = analysis.used_depth;
      notes.rejected = analysis.rejected;
    } else if (detector_name == "color") {
      perception::ColorDetectorOptions color_options;
      color_options.depth_unit_m = calibration.depth_unit_m;
      detections = perception::ColorDetector(color_options).detect(frame);
    } else if (detector_name == "yolo") {
      perception::YoloOptions yolo;
      yolo.cfg_path = cfg;
      yolo.weights_path = weights;
      yolo.names_path = names;
      yolo.confidence_threshold = threshold;
      detections = tabletop.gate_boxes(perception::YoloDetector(yolo).detect(frame), analysis);
      notes.support_plane_checked = analysis.used_depth;
      notes.rejected = analysis.rejected;
    } else {
      std::cerr << "robot perceive: --detector must be tabletop, color or yolo, not '" << detector_name << "'\n";
      return kExitUsage;
    }
    const std::vector<perception::ObjectEstimate> estimates = localiser.localise(detections, frame.depth);
    std::cout << perception::perception_report_json(detector_name, detections, estimates, notes);
    if (!annotated.empty()) write_image(annotated, perception::annotate(frame.colour, detections, estimates));
    if (!ply.empty()) perception::write_ply(localiser.geometry().back_project(frame.depth, frame.colour), ply);
  } catch (const perception::PerceptionError& error) {
    std::cerr << "robot perceive: " << error.what() << "\n";
    return exit_code_for(error);
  }
  return 0;
}

int run_render(const std::vector<std::string>& args) {
  po::options_description options("options");
  std::string scene_path, camera, rgb, depth, truth;
  bool no_noise = false, no_shadow = false;
  options.add_options()("help,h", "this help")
      ("scene", po::value(&scene_path)->required(), "scene JSON file")
      ("rgb", po::value(&rgb)->required(), "colour image to write (PNG)")
      ("depth", po::value(&depth)->required(), "16-bit depth PNG to write")
      ("truth", po::value(&truth), "ground truth JSON to write")
      ("camera", po::value(&camera), "camera JSON file (default: Kinect v1 registered)")
      ("no-noise", po::bool_switch(&no_noise), "no depth or colour noise")
      ("no-shadow", po::bool_switch(&no_shadow), "no projector shadow");
  po::variables_map values;
  const int stop = parse("render", "--scene FILE --rgb OUT --depth OUT [--truth OUT.json] [options]", options,
                         args, values);
  if (stop >= 0) return stop;
  try {
    const perception::Scene scene = perception::load_scene(scene_path);
    const perception::RgbdCalibration calibration =
        camera.empty() ? perception::kinect_v1_registered() : perception::load_calibration(camera);
    perception::SensorModel sensor;
    sensor.depth_noise = !no_noise;
    sensor.colour_noise_sigma = no_noise ? 0.0 : sensor.colour_noise_sigma;
    sensor.projector_shadow = !no_shadow;
    const perception::RenderedFrame rendered = perception::render(scene, calibration, sensor);
    perception::save_frame(rendered.frame, rgb, depth);
    if (!truth.empty()) {
      try {
        lookahead::support::write_output_file(truth, perception::truth_to_json(rendered));
      } catch (const lookahead::support::OutputFileError& error) {
        throw perception::PerceptionError(perception::PerceptionErrorKind::file_not_found, error.what());
      }
    }
  } catch (const perception::PerceptionError& error) {
    std::cerr << "robot render: " << error.what() << "\n";
    return exit_code_for(error);
  }
  return 0;
}

const lookahead::robot::app::CommandRegistrar perceive_command{
    "perceive", "detect and locate objects in an RGB-D frame (JSON out)", &run_perceive};
const lookahead::robot::app::CommandRegistrar render_command{
    "render", "render a synthetic RGB-D frame of a scene file", &run_render};

}  // namespace
