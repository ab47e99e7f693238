// Perception speed on 640x480 frames: registration + localisation of 10 objects (target
// < 5 ms), colour detection (target < 10 ms), tabletop segmentation + shape classification +
// localisation on the simulation's wooden-table view (target < 10 ms), back-projection, and
// the renderer for scale.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "lookahead/robot/perception/color_detector.hpp"
#include "lookahead/robot/perception/localiser.hpp"
#include "lookahead/robot/perception/registration.hpp"
#include "lookahead/robot/perception/renderer.hpp"
#include "lookahead/robot/perception/tabletop_detector.hpp"
#include "lookahead/robot/perception/yolo_detector.hpp"

using namespace lookahead::robot::perception;

namespace {

// Ten fruit on a table, rendered once with the unregistered Kinect model.
struct TenObjects {
  RenderedFrame rendered;
  std::vector<Detection> detections;  // ground-truth masks
  TenObjects() {
    Scene scene;
    for (int i = 0; i < 7; ++i) scene.add_apple(-0.2 + 0.066 * i, (i % 2) * 0.1 - 0.05);
    for (int i = 0; i < 3; ++i) scene.add_banana(-0.15 + 0.15 * i, 0.17, 0.3 * i);
    scene.camera_to_robot = look_at({0.0, -0.6, 0.55}, {0.0, 0.05, 0.0});
    rendered = render(scene, kinect_v1_unregistered());
    for (const GroundTruthObject& truth : rendered.truth) {
      Detection detection;
      detection.object_class = truth.object_class;
      detection.box = truth.visible_box();
      detection.mask = truth.visible_mask(detection.box).clone();
      detections.push_back(detection);
    }
  }
};

const TenObjects& ten_objects() {
  static const TenObjects data;
  return data;
}

void BM_RegistrationAndLocalisation10(benchmark::State& state) {
  const TenObjects& data = ten_objects();
  const Localiser localiser(data.rendered.calibration);
  for (auto _ : state) {
    cv::Mat registered = localiser.geometry().register_colour(data.rendered.frame.colour, data.rendered.frame.depth);
    auto estimates = localiser.localise(data.detections, data.rendered.frame.depth);
    benchmark::DoNotOptimize(registered.data);
    benchmark::DoNotOptimize(estimates.data());
  }
}
BENCHMARK(BM_RegistrationAndLocalisation10)->Unit(benchmark::kMillisecond);

void BM_Registration(benchmark::State& state) {
  const TenObjects& data = ten_objects();
  const DepthGeometry geometry(data.rendered.calibration);
  for (auto _ : state) {
    cv::Mat registered = geometry.register_colour(data.rendered.frame.colour, data.rendered.frame.depth);
    benchmark::DoNotOptimize(registered.data);
  }
}
BENCHMARK(BM_Registration)->Unit(benchmark::kMillisecond);

void BM_Localisation10(benchmark::State& state) {
  const TenObjects& data = ten_objects();
  const Localiser localiser(data.rendered.calibration);
  for (auto _ : state) {
    auto estimates = localiser.localise(data.detections, data.rendered.frame.depth);
    benchmark::DoNotOptimize(estimates.data());
  }
}
BENCHMARK(BM_Localisation10)->Unit(benchmark::kMillisecond);

void BM_BackProjection(benchmark::State& state) {
  const TenObjects& data = ten_objects();
  const DepthGeometry geometry(data.rendered.calibration);
  for (auto _ : state) {
    PointCloud cloud = geometry.back_project(data.rendered.frame.depth);
    benchmark::DoNotOptimize(cloud.z.data());
  }
}
BENCHMARK(BM_BackProjection)->Unit(benchmark::kMillisecond);

void BM_ColorDetection(benchmark::State& state) {
  const TenObjects& data = ten_objects();
  const DepthGeometry geometry(data.rendered.calibration);
  const RgbdFrame frame{geometry.register_colour(data.rendered.frame.colour, data.rendered.frame.depth),
                        data.rendered.frame.depth};
  const ColorDetector detector;
  std::size_t found = 0;
  for (auto _ : state) {
    auto detections = detector.detect(frame);
    found = detections.size();
    benchmark::DoNotOptimize(detections.data());
  }
  state.counters["detections"] = double(found);
}
BENCHMARK(BM_ColorDetection)->Unit(benchmark::kMillisecond);

// The executor's simulated view: touching fruit (two bananas side by side, an apple against
// a banana) and the basket on a wooden table; support plane, objects, splits, models, centres.
void BM_TabletopPerception(benchmark::State& state) {
  Scene scene;
  scene.table = Table::wooden();
  scene.camera_to_robot = look_at({0.80, 0.05, 0.60}, {0.22, 0.05, 0.0});
  scene.add_basket(0.175, -0.18, 0.12, 0.10);
  scene.add_banana(0.22, 0.10, 0.4);
  scene.add_banana(0.22 - 0.041 * std::sin(0.4), 0.10 + 0.041 * std::cos(0.4), 0.4);
  scene.add_banana(0.12, 0.25, -0.3);
  scene.add_apple(0.12 + 0.057 * std::sin(-0.3), 0.25 - 0.057 * std::cos(-0.3));
  scene.add_apple(0.30, 0.02);
  const RenderedFrame rendered = render(scene);
  const TabletopDetector detector(rendered.calibration);
  const Localiser localiser(rendered.calibration);
  std::size_t found = 0;
  for (auto _ : state) {
    const std::vector<Detection> detections = detector.detect(rendered.frame);
    const std::vector<ObjectEstimate> estimates = localiser.localise(detections, rendered.frame.depth);
    found = detections.size();
    benchmark::DoNotOptimize(estimates.data());
  }
  state.counters["detections"] = double(found);
}
BENCHMARK(BM_TabletopPerception)->Unit(benchmark::kMillisecond);

void BM_RenderTableScene(benchmark::State& state) {
  std::mt19937 rng(1);
  RandomSceneOptions options;
  options.min_apples = options.max_apples = 4;
  options.min_bananas = options.max_bananas = 1;
  options.basket_probability = 1.0;
  const Scene scene = make_random_scene(options, rng);
  for (auto _ : state) {
    RenderedFrame rendered = render(scene);
    benchmark::DoNotOptimize(rendered.frame.depth.data);
  }
}
BENCHMARK(BM_RenderTableScene)->Unit(benchmark::kMillisecond)->Iterations(5);

// YOLOv3-tiny's architecture at 416x416 with random weights of the right size: the same
// arithmetic as with trained weights (which the project does not ship).
void BM_YoloV3TinyForward416(benchmark::State& state) {
  const std::string cfg = LOOKAHEAD_SOURCE_DIR "/tests/robot/perception/data/yolov3-tiny.cfg";
  std::ifstream in(cfg);
  std::stringstream text;
  text << in.rdbuf();
  const DarknetCfgSummary summary = summarise_darknet_cfg(text.str());
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "lookahead_bench_yolo";
  std::filesystem::create_directories(dir);
  {
    std::ofstream weights(dir / "random.weights", std::ios::binary);
    const std::int32_t version[3] = {0, 2, 0};
    const std::uint64_t seen = 0;
    weights.write(reinterpret_cast<const char*>(version), sizeof(version));
    weights.write(reinterpret_cast<const char*>(&seen), sizeof(seen));
    std::mt19937 rng(1);
    std::uniform_real_distribution<float> value(0.05f, 0.5f);
    std::vector<float> values(summary.parameter_count);
    for (float& v : values) v = value(rng);
    weights.write(reinterpret_cast<const char*>(values.data()), std::streamsize(values.size() * sizeof(float)));
    std::ofstream names(dir / "coco.names");
    for (int i = 0; i < summary.classes; ++i) names << "class" << i << "\n";
  }
  YoloOptions options;
  options.cfg_path = cfg;
  options.weights_path = (dir / "random.weights").string();
  options.names_path = (dir / "coco.names").string();
  const YoloDetector detector(options);
  const cv::Mat image(480, 640, CV_8UC3, cv::Scalar(90, 120, 150));
  for (auto _ : state) {
    auto outputs = detector.forward(image);
    benchmark::DoNotOptimize(outputs.data());
  }
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_YoloV3TinyForward416)->Unit(benchmark::kMillisecond)->Iterations(10);

}  // namespace

BENCHMARK_MAIN();
