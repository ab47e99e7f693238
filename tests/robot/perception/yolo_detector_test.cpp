// YOLO through OpenCV DNN: the real darknet loading path with a tiny generated model and
// random weights, file errors, and box decoding / NMS on synthetic output tensors.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <random>
#include <vector>
#include <algorithm>
#include <iterator>

#include "lookahead/robot/perception/errors.hpp"
#include "lookahead/robot/perception/yolo_detector.hpp"
#include "test_util.hpp"

using namespace lookahead::robot::perception;

namespace {

// A two-layer YOLO with one [yolo] head over 3 classes; 32x32 input -> 16x16 grid x 3 anchors.
const char* kTinyCfg = R"([net]
width=32
height=32
channels=3

[convolutional]
batch_normalize=1
filters=8
size=3
stride=2
pad=1
activation=leaky

[convolutional]
filters=24
size=1
stride=1
pad=1
activation=linear

[yolo]
mask=0,1,2
anchors=4,6, 8,10, 14,18
classes=3
num=3
)";

// Darknet weights: version 0.2.0, 64-bit "seen", then per conv layer biases,
// [scales, means, variances if batch-normalised], weights.
void write_weights(const std::string& path, std::size_t floats, unsigned seed) {
  std::ofstream out(path, std::ios::binary);
  const std::int32_t version[3] = {0, 2, 0};
  const std::uint64_t seen = 0;
  out.write(reinterpret_cast<const char*>(version), sizeof(version));
  out.write(reinterpret_cast<const char*>(&seen), sizeof(seen));
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> value(0.05f, 0.5f);  // positive: variances must be
  std::vector<float> values(floats);
  for (float& v : values) v = value(rng);
  out.write(reinterpret_cast<const char*>(values.data()), std::streamsize(values.size() * sizeof(float)));
}

constexpr std::size_t kTinyParameters = (8 * 4 + 8 * 3 * 3 * 3) + (24 + 24 * 8);

struct TinyModel {
  perception_test::TempDir dir{"yolo"};
  YoloOptions options;
  TinyModel() {
    perception_test::write_text(dir.file("tiny.cfg"), kTinyCfg);
    write_weights(dir.file("tiny.weights"), kTinyParameters, 5);
    perception_test::write_text(dir.file("tiny.names"), "apple\nbanana\nbowl\n");
    options.cfg_path = dir.file("tiny.cfg");
    options.weights_path = dir.file("tiny.weights");
    options.names_path = dir.file("tiny.names");
    options.input_width = options.input_height = 32;
    options.confidence_threshold = 0.0f;
  }
};

PerceptionErrorKind kind_of(const YoloOptions& options) {
  try {
    YoloDetector detector(options);
  } catch (const PerceptionError& error) {
    return error.kind();
  }
  ADD_FAILURE() << "the model loaded";
  return PerceptionErrorKind::unavailable;
}

cv::Mat output_rows(const std::vector<std::vector<float>>& rows) {
  cv::Mat out(int(rows.size()), int(rows[0].size()), CV_32F);
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (std::size_t c = 0; c < rows[r].size(); ++c) out.at<float>(int(r), int(c)) = rows[r][c];
  return out;
}

}  // namespace

TEST(DarknetCfg, SummaryCountsClassesAndParameters) {
  const DarknetCfgSummary summary = summarise_darknet_cfg(kTinyCfg);
  EXPECT_EQ(summary.classes, 3);
  EXPECT_EQ(summary.width, 32);
  EXPECT_EQ(summary.parameter_count, kTinyParameters);
  EXPECT_THROW(summarise_darknet_cfg("[convolutional]\nfilters=3\n"), PerceptionError);
  EXPECT_THROW(summarise_darknet_cfg("[net]\n[route]\nlayers=-3\n"), PerceptionError);
}

TEST(YoloDetector, LoadsTinyDarknetModelAndRuns) {
  TinyModel model;
  const YoloDetector detector(model.options);
  EXPECT_EQ(detector.names().size(), 3u);
  cv::Mat image(48, 64, CV_8UC3);
  cv::randu(image, cv::Scalar::all(0), cv::Scalar::all(255));
  const std::vector<cv::Mat> outputs = detector.forward(image);
  ASSERT_EQ(outputs.size(), 1u);
  EXPECT_EQ(outputs[0].rows, 16 * 16 * 3);
  EXPECT_EQ(outputs[0].cols, 5 + 3);
  for (int r = 0; r < outputs[0].rows; ++r) {
    const float* row = outputs[0].ptr<float>(r);
    ASSERT_GE(row[4], 0.0f);  // objectness is a probability
    ASSERT_LE(row[4], 1.0f);
  }
  const std::vector<Detection> detections = detector.detect(RgbdFrame{image, cv::Mat()});
  ASSERT_FALSE(detections.empty());  // threshold 0: the random network proposes boxes
  for (const Detection& detection : detections) {
    EXPECT_TRUE((detection.box & cv::Rect(0, 0, 64, 48)) == detection.box);
    EXPECT_EQ(detection.mask.size(), detection.box.size());
    EXPECT_EQ(detection.mask_pixels(), detection.box.area());  // box detector: full masks
    EXPECT_EQ(std::string(detection.label) == "bowl", detection.object_class == ObjectClass::basket);
  }
  for (std::size_t i = 1; i < detections.size(); ++i) {
    EXPECT_GE(detections[i - 1].confidence, detections[i].confidence);
  }
  // A class filter without "bowl" drops the basket detections.
  YoloOptions fruit_only = model.options;
  fruit_only.class_filter = {{"apple", ObjectClass::apple}};
  for (const Detection& detection : YoloDetector(fruit_only).detect(RgbdFrame{image, cv::Mat()})) {
    EXPECT_EQ(detection.label, "apple");
  }
}

TEST(YoloDetector, MissingAndMismatchedFilesGiveClearErrors) {
  TinyModel model;
  YoloOptions options = model.options;
  options.weights_path = model.dir.file("none.weights");
  EXPECT_EQ(kind_of(options), PerceptionErrorKind::file_not_found);
  options = model.options;
  options.cfg_path.clear();
  EXPECT_EQ(kind_of(options), PerceptionErrorKind::bad_value);
  // coco.names (80 classes) with a 3-class cfg.
  std::string eighty;
  for (int i = 0; i < 80; ++i) eighty += "class" + std::to_string(i) + "\n";
  perception_test::write_text(model.dir.file("coco.names"), eighty);
  options = model.options;
  options.names_path = model.dir.file("coco.names");
  try {
    YoloDetector detector(options);
    FAIL();
  } catch (const PerceptionError& error) {
    EXPECT_EQ(error.kind(), PerceptionErrorKind::model_mismatch);
    EXPECT_NE(std::string(error.what()).find("3 classes"), std::string::npos) << error.what();
  }
  // Weights of another network (one float short).
  write_weights(model.dir.file("short.weights"), kTinyParameters - 1, 5);
  options = model.options;
  options.weights_path = model.dir.file("short.weights");
  EXPECT_EQ(kind_of(options), PerceptionErrorKind::model_mismatch);
  // Garbage cfg.
  perception_test::write_text(model.dir.file("bad.cfg"), "hello\n");
  options = model.options;
  options.cfg_path = model.dir.file("bad.cfg");
  EXPECT_EQ(kind_of(options), PerceptionErrorKind::bad_file);
  options = model.options;
  options.input_width = 30;
  EXPECT_EQ(kind_of(options), PerceptionErrorKind::bad_value);
}

// The YOLO files go through the guarded reader's checks: devices, directories and FIFOs are
// refused by name, names and cfg files are held to the input cap, weights to their own cap.
PerceptionError load_error(const YoloOptions& options) {
  try {
    YoloDetector detector(options);
  } catch (const PerceptionError& error) {
    return error;
  }
  ADD_FAILURE() << "the model loaded";
  return PerceptionError(PerceptionErrorKind::unavailable, "loaded");
}

TEST(YoloDetector, FilesThatAreNotRegularAreRefusedByName) {
  TinyModel model;
  const std::string fifo = model.dir.file("names.fifo");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  for (const std::string& path : {std::string("/dev/zero"), fifo, model.dir.file("")}) {
    for (std::string YoloOptions::*file : {&YoloOptions::names_path, &YoloOptions::weights_path}) {
      YoloOptions options = model.options;
      options.*file = path;
      const PerceptionError error = load_error(options);
      EXPECT_EQ(error.kind(), PerceptionErrorKind::bad_file) << path << ": " << error.what();
      EXPECT_EQ(error.path(), path);
      EXPECT_NE(std::string(error.what()).find("not a regular file"), std::string::npos) << error.what();
    }
  }
}

TEST(YoloDetector, NamesFileOverTheInputCapIsRefusedWeightsHaveTheirOwnCap) {
  TinyModel model;
  std::string many;
  for (int i = 0; i < 100; ++i) many += "apple\nbanana\nbowl\n";
  perception_test::write_text(model.dir.file("big.names"), many);  // 1700 bytes
  ::setenv("LOOKAHEAD_MAX_INPUT_BYTES", "1K", 1);
  YoloOptions options = model.options;
  options.names_path = model.dir.file("big.names");
  const PerceptionError names = load_error(options);
  EXPECT_EQ(names.kind(), PerceptionErrorKind::bad_file) << names.what();
  EXPECT_EQ(names.path(), options.names_path);
  EXPECT_NE(std::string(names.what()).find("too large"), std::string::npos) << names.what();
  // The tiny model's weights (over 1 KiB) are within the weights cap, which the input cap
  // does not lower.
  EXPECT_EQ(yolo_weights_max_bytes(), kYoloWeightsMaxBytes);
  EXPECT_NO_THROW(YoloDetector detector(model.options));
  ::unsetenv("LOOKAHEAD_MAX_INPUT_BYTES");
  // A (sparse) weights file one byte over the weights cap is refused before it is read.
  const std::string huge = model.dir.file("huge.weights");
  perception_test::write_text(huge, "");
  ASSERT_EQ(::truncate(huge.c_str(), static_cast<off_t>(kYoloWeightsMaxBytes + 1)), 0);
  options = model.options;
  options.weights_path = huge;
  const PerceptionError weights = load_error(options);
  EXPECT_EQ(weights.kind(), PerceptionErrorKind::bad_file) << weights.what();
  EXPECT_EQ(weights.path(), huge);
  EXPECT_NE(std::string(weights.what()).find("too large"), std::string::npos) << weights.what();
}

TEST(YoloDecoding, BoxesFromSyntheticOutput) {
  // Rows: cx, cy, w, h (relative), objectness, scores for 3 classes.
  const cv::Mat out = output_rows({{0.5f, 0.5f, 0.25f, 0.5f, 0.9f, 0.1f, 0.8f, 0.05f},
                                   {0.1f, 0.2f, 0.1f, 0.1f, 0.2f, 0.1f, 0.12f, 0.14f},
                                   {0.9f, 0.9f, 0.2f, 0.2f, 0.7f, 0.6f, 0.0f, 0.0f}});
  const std::vector<RawBox> boxes = decode_yolo_outputs({out}, cv::Size(640, 480), 0.15f);
  ASSERT_EQ(boxes.size(), 2u);  // the middle row's best score 0.14 is under 15 %
  EXPECT_EQ(boxes[0].class_id, 1);
  EXPECT_FLOAT_EQ(boxes[0].confidence, 0.8f);
  EXPECT_FLOAT_EQ(boxes[0].box.x, 320 - 80);
  EXPECT_FLOAT_EQ(boxes[0].box.y, 240 - 120);
  EXPECT_FLOAT_EQ(boxes[0].box.width, 160);
  EXPECT_FLOAT_EQ(boxes[0].box.height, 240);
  EXPECT_EQ(boxes[1].class_id, 0);
  EXPECT_FLOAT_EQ(boxes[1].box.x, 576 - 64);
  EXPECT_THROW(decode_yolo_outputs({cv::Mat(3, 4, CV_32F)}, cv::Size(10, 10), 0.1f), PerceptionError);
}

TEST(YoloDecoding, NonMaximumSuppressionPerClass) {
  std::vector<RawBox> boxes = {
      {0, 0.9f, {100, 100, 50, 50}},  // kept
      {0, 0.8f, {105, 102, 50, 50}},  // IoU ~0.8 with the first: suppressed
      {1, 0.7f, {104, 101, 50, 50}},  // other class: kept
      {0, 0.6f, {300, 300, 40, 40}},  // apart: kept
      {0, 0.95f, {130, 100, 50, 50}},  // IoU 0.25 with the first: both kept
  };
  const std::vector<std::size_t> kept = non_maximum_suppression(boxes, 0.45f);
  EXPECT_EQ(kept, (std::vector<std::size_t>{4, 0, 2, 3}));
  EXPECT_EQ(non_maximum_suppression(boxes, 0.1f), (std::vector<std::size_t>{4, 2, 3}));
  EXPECT_TRUE(non_maximum_suppression({}, 0.5f).empty());
}

// The YOLOv3-tiny architecture (the cfg Debian's darknet package ships): the parameter count
// must give the published weights file size, 35,434,956 bytes; with random weights of that
// size OpenCV loads it and produces its two output heads (13x13 and 26x26 cells, 3 anchors,
// 80 COCO classes) for a 416x416 input.
TEST(YoloDetector, YoloV3TinyArchitectureLoadsWithRandomWeights) {
  const std::string cfg = LOOKAHEAD_SOURCE_DIR "/tests/robot/perception/data/yolov3-tiny.cfg";
  std::ifstream in(cfg);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const DarknetCfgSummary summary = summarise_darknet_cfg(text);
  EXPECT_EQ(summary.classes, 80);
  EXPECT_EQ(20 + 4 * summary.parameter_count, 35434956u);
  perception_test::TempDir dir("yolov3tiny");
  write_weights(dir.file("random.weights"), summary.parameter_count, 9);
  std::string names;
  for (int i = 0; i < 80; ++i) names += i == 47 ? "apple\n" : i == 46 ? "banana\n" : "class" + std::to_string(i) + "\n";
  perception_test::write_text(dir.file("coco.names"), names);
  YoloOptions options;
  options.cfg_path = cfg;
  options.weights_path = dir.file("random.weights");
  options.names_path = dir.file("coco.names");
  const YoloDetector detector(options);
  const std::vector<cv::Mat> outputs = detector.forward(cv::Mat(480, 640, CV_8UC3, cv::Scalar(90, 120, 150)));
  ASSERT_EQ(outputs.size(), 2u);
  std::vector<int> rows = {outputs[0].rows, outputs[1].rows};
  std::sort(rows.begin(), rows.end());
  EXPECT_EQ(rows, (std::vector<int>{13 * 13 * 3, 26 * 26 * 3}));
  EXPECT_EQ(outputs[0].cols, 85);
}
