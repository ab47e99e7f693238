// YOLO through OpenCV DNN: file checks, output decoding, NMS.
#include "lookahead/robot/perception/yolo_detector.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <numeric>
#include <sstream>

#include "json_util.hpp"
#include "lookahead/robot/perception/errors.hpp"
#include "lookahead/support/input_file.hpp"

namespace lookahead::robot::perception {

namespace {

std::string trim(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return {};
  const auto last = text.find_last_not_of(" \t\r\n");
  return text.substr(first, last - first + 1);
}

std::vector<int> parse_ints(const std::string& text) {
  std::vector<int> values;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) {
    item = trim(item);
    if (!item.empty()) values.push_back(std::stoi(item));
  }
  return values;
}

// The guarded reader's checks (a readable regular file within `max_bytes`) without reading:
// OpenCV opens the cfg and the weights itself.
void require_file(const std::string& path, const char* what, std::uint64_t max_bytes) {
  if (path.empty()) {
    throw PerceptionError(PerceptionErrorKind::bad_value, std::string("YOLO needs a ") + what + " file");
  }
  try {
    support::check_input_file(path, support::InputLimits{max_bytes});
  } catch (const support::InputFileError& error) {
    const bool missing = error.problem() == support::InputFileProblem::NotFound;
    throw PerceptionError(missing ? PerceptionErrorKind::file_not_found : PerceptionErrorKind::bad_file,
                          std::string(what) + " file: " + std::string(error.what()).substr(path.size() + 2),
                          path);
  }
}

std::vector<std::string> read_names(const std::string& path) {
  std::stringstream stream(detail::read_text_file(path));
  std::vector<std::string> names;
  std::string line;
  while (std::getline(stream, line)) {
    line = trim(line);
    if (!line.empty()) names.push_back(line);
  }
  return names;
}

}  // namespace

std::uint64_t yolo_weights_max_bytes() {
  return std::max(kYoloWeightsMaxBytes, support::default_max_input_bytes());
}

DarknetCfgSummary summarise_darknet_cfg(const std::string& cfg_text) {
  struct Section {
    std::string name;
    std::map<std::string, std::string> keys;
  };
  std::vector<Section> sections;
  std::stringstream stream(cfg_text);
  std::string line;
  while (std::getline(stream, line)) {
    const auto hash = line.find_first_of("#;");
    line = trim(hash == std::string::npos ? line : line.substr(0, hash));
    if (line.empty()) continue;
    if (line.front() == '[' && line.back() == ']') {
      sections.push_back({line.substr(1, line.size() - 2), {}});
    } else if (!sections.empty()) {
      const auto equals = line.find('=');
      if (equals != std::string::npos) {
        sections.back().keys[trim(line.substr(0, equals))] = trim(line.substr(equals + 1));
      }
    }
  }
  DarknetCfgSummary summary;
  if (sections.empty() || (sections.front().name != "net" && sections.front().name != "network")) {
    throw PerceptionError(PerceptionErrorKind::bad_file, "a darknet cfg starts with [net]");
  }
  auto get = [](const Section& section, const char* key, int fallback) {
    const auto it = section.keys.find(key);
    return it == section.keys.end() ? fallback : std::stoi(it->second);
  };
  try {
    summary.width = get(sections.front(), "width", 0);
    summary.height = get(sections.front(), "height", 0);
    summary.channels = get(sections.front(), "channels", 3);
    // Output channels of every layer, to size the convolutions' weights.
    std::vector<int> channels;
    int current = summary.channels;
    bool countable = true;
    for (std::size_t i = 1; i < sections.size(); ++i) {
      const Section& section = sections[i];
      const int index = static_cast<int>(channels.size());
      if (section.name == "convolutional") {
        const int filters = get(section, "filters", 1), size = get(section, "size", 1);
        const int groups = std::max(1, get(section, "groups", 1));
        const bool batch_normalize = get(section, "batch_normalize", 0) != 0;
        summary.parameter_count += std::size_t(filters) * (batch_normalize ? 4 : 1) +
                                   std::size_t(filters) * std::size_t(current / groups) * std::size_t(size * size);
        current = filters;
      } else if (section.name == "route") {
        const auto it = section.keys.find("layers");
        if (it == section.keys.end()) throw PerceptionError(PerceptionErrorKind::bad_file, "[route] without layers");
        int total = 0;
        for (int layer : parse_ints(it->second)) {
          const int absolute = layer < 0 ? index + layer : layer;
          if (absolute < 0 || absolute >= index) {
            throw PerceptionError(PerceptionErrorKind::bad_file, "[route] refers to a missing layer");
          }
          total += channels[std::size_t(absolute)];
        }
        current = total / std::max(1, get(section, "groups", 1));
      } else if (section.name == "yolo" || section.name == "region") {
        summary.classes = get(section, "classes", -1);
      } else if (section.name == "connected" || section.name == "local" || section.name == "deconvolutional") {
        countable = false;  // parameter layout not followed here: skip the size check
      }
      channels.push_back(current);
    }
    if (!countable) summary.parameter_count = 0;
  } catch (const std::invalid_argument&) {
    throw PerceptionError(PerceptionErrorKind::bad_file, "a darknet cfg value is not a number");
  } catch (const std::out_of_range&) {
    throw PerceptionError(PerceptionErrorKind::bad_file, "a darknet cfg value is out of range");
  }
  return summary;
}

std::vector<RawBox> decode_yolo_outputs(const std::vector<cv::Mat>& outputs, cv::Size image_size,
                                        float confidence_threshold) {
  std::vector<RawBox> boxes;
  for (const cv::Mat& output : outputs) {
    if (output.dims != 2 || output.type() != CV_32F || output.cols < 6) {
      throw PerceptionError(PerceptionErrorKind::bad_value,
                            "YOLO output must be a 2-D float blob of rows [cx, cy, w, h, obj, scores...]");
    }
    for (int row = 0; row < output.rows; ++row) {
      const float* data = output.ptr<float>(row);
      const float* scores = data + 5;
      const int classes = output.cols - 5;
      const int best = static_cast<int>(std::max_element(scores, scores + classes) - scores);
      const float confidence = scores[best];
      if (!(confidence > confidence_threshold)) continue;
      const float w = data[2] * float(image_size.width), h = data[3] * float(image_size.height);
      const float cx = data[0] * float(image_size.width), cy = data[1] * float(image_size.height);
      boxes.push_back({best, confidence, cv::Rect2f(cx - w / 2, cy - h / 2, w, h)});
    }
  }
  return boxes;
}

std::vector<std::size_t> non_maximum_suppression(const std::vector<RawBox>& boxes, float iou_threshold) {
  std::vector<std::size_t> order(boxes.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return boxes[a].confidence > boxes[b].confidence; });
  std::vector<std::size_t> kept;
  std::vector<bool> suppressed(boxes.size(), false);
  for (std::size_t i = 0; i < order.size(); ++i) {
    const std::size_t a = order[i];
    if (suppressed[a]) continue;
    kept.push_back(a);
    for (std::size_t k = i + 1; k < order.size(); ++k) {
      const std::size_t b = order[k];
      if (suppressed[b] || boxes[b].class_id != boxes[a].class_id) continue;
      const float inter = (boxes[a].box & boxes[b].box).area();
      const float uni = boxes[a].box.area() + boxes[b].box.area() - inter;
      if (uni > 0 && inter / uni > iou_threshold) suppressed[b] = true;
    }
  }
  return kept;
}

YoloDetector::YoloDetector(YoloOptions options) : options_(std::move(options)) {
  const std::uint64_t text_cap = support::default_max_input_bytes();
  require_file(options_.cfg_path, "cfg", text_cap);
  require_file(options_.weights_path, "weights", yolo_weights_max_bytes());
  require_file(options_.names_path, "names", text_cap);
  if (options_.input_width <= 0 || options_.input_height <= 0 || options_.input_width % 32 != 0 ||
      options_.input_height % 32 != 0) {
    throw PerceptionError(PerceptionErrorKind::bad_value, "YOLO input size must be a positive multiple of 32");
  }
  if (!(options_.confidence_threshold >= 0 && options_.confidence_threshold <= 1) ||
      !(options_.nms_iou_threshold >= 0 && options_.nms_iou_threshold <= 1)) {
    throw PerceptionError(PerceptionErrorKind::bad_value, "YOLO thresholds must be in [0, 1]");
  }
  names_ = read_names(options_.names_path);
  if (names_.empty()) {
    throw PerceptionError(PerceptionErrorKind::bad_file, "names file lists no classes", options_.names_path);
  }
  DarknetCfgSummary summary;
  try {
    summary = summarise_darknet_cfg(detail::read_text_file(options_.cfg_path));
  } catch (const PerceptionError& error) {
    throw PerceptionError(error.kind(), error.what(), options_.cfg_path);
  }
  if (summary.classes < 0) {
    throw PerceptionError(PerceptionErrorKind::bad_file, "cfg has no [yolo] or [region] layer", options_.cfg_path);
  }
  if (static_cast<std::size_t>(summary.classes) != names_.size()) {
    throw PerceptionError(PerceptionErrorKind::model_mismatch,
                          "cfg declares " + std::to_string(summary.classes) + " classes, names file " +
                              options_.names_path + " lists " + std::to_string(names_.size()),
                          options_.cfg_path);
  }
  if (summary.parameter_count > 0) {
    // Darknet weights: int32 major, minor, revision; "seen" is 64-bit from version 0.2 on.
    std::ifstream weights(options_.weights_path, std::ios::binary);
    std::int32_t version[3] = {0, 0, 0};
    weights.read(reinterpret_cast<char*>(version), sizeof(version));
    if (!weights) {
      throw PerceptionError(PerceptionErrorKind::bad_file, "weights file too short for its header",
                            options_.weights_path);
    }
    const bool wide_seen = version[0] * 10 + version[1] >= 2 && version[0] < 1000 && version[1] < 1000;
    const std::uintmax_t header = 12 + (wide_seen ? 8 : 4);
    const std::uintmax_t expected = header + 4 * summary.parameter_count;
    const std::uintmax_t actual = std::filesystem::file_size(options_.weights_path);
    if (actual != expected) {
      throw PerceptionError(PerceptionErrorKind::model_mismatch,
                            "weights file has " + std::to_string(actual) + " bytes, the cfg " +
                                options_.cfg_path + " needs " + std::to_string(expected),
                            options_.weights_path);
    }
  }
  try {
    net_ = cv::dnn::readNetFromDarknet(options_.cfg_path, options_.weights_path);
    net_.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
    net_.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);
    output_names_ = net_.getUnconnectedOutLayersNames();
  } catch (const cv::Exception& error) {
    throw PerceptionError(PerceptionErrorKind::bad_file, std::string("OpenCV could not load the model: ") + error.what(),
                          options_.cfg_path);
  }
  if (net_.empty() || output_names_.empty()) {
    throw PerceptionError(PerceptionErrorKind::bad_file, "OpenCV loaded an empty network", options_.cfg_path);
  }
}

std::vector<cv::Mat> YoloDetector::forward(const cv::Mat& colour) const {
  if (colour.type() != CV_8UC3 || colour.empty()) {
    throw PerceptionError(PerceptionErrorKind::bad_value, "YOLO needs a CV_8UC3 image");
  }
  const cv::Mat blob = cv::dnn::blobFromImage(colour, 1.0 / 255.0,
                                              cv::Size(options_.input_width, options_.input_height),
                                              cv::Scalar(), /*swapRB=*/true, /*crop=*/false);
  std::vector<cv::Mat> outputs;
  try {
    net_.setInput(blob);
    net_.forward(outputs, output_names_);
  } catch (const cv::Exception& error) {
    throw PerceptionError(PerceptionErrorKind::bad_file, std::string("YOLO forward pass failed: ") + error.what(),
                          options_.cfg_path);
  }
  return outputs;
}

std::vector<Detection> YoloDetector::detect(const RgbdFrame& frame) const {
  const std::vector<cv::Mat> outputs = forward(frame.colour);
  std::vector<RawBox> boxes = decode_yolo_outputs(outputs, frame.colour.size(), options_.confidence_threshold);
  // Keep only the classes we act on, then suppress per class.
  std::vector<RawBox> wanted;
  std::vector<ObjectClass> wanted_class;
  for (const RawBox& box : boxes) {
    if (box.class_id < 0 || std::size_t(box.class_id) >= names_.size()) {
      throw PerceptionError(PerceptionErrorKind::model_mismatch, "network output has more classes than the names file",
                            options_.names_path);
    }
    for (const auto& [label, object_class] : options_.class_filter) {
      if (names_[std::size_t(box.class_id)] == label) {
        wanted.push_back(box);
        wanted_class.push_back(object_class);
        break;
      }
    }
  }
  const cv::Rect image(0, 0, frame.colour.cols, frame.colour.rows);
  std::vector<Detection> detections;
  for (std::size_t index : non_maximum_suppression(wanted, options_.nms_iou_threshold)) {
    const RawBox& raw = wanted[index];
    const cv::Rect box = cv::Rect(cv::Point(int(std::floor(raw.box.x)), int(std::floor(raw.box.y))),
                                  cv::Point(int(std::ceil(raw.box.x + raw.box.width)),
                                            int(std::ceil(raw.box.y + raw.box.height)))) &
                         image;
    if (box.area() == 0) continue;
    Detection detection;
    detection.object_class = wanted_class[index];
    detection.label = names_[std::size_t(raw.class_id)];
    detection.confidence = raw.confidence;
    detection.box = box;
    detection.mask = cv::Mat(box.size(), CV_8UC1, cv::Scalar(255));  // a box detector
    detections.push_back(std::move(detection));
  }
  return detections;
}

}  // namespace lookahead::robot::perception
