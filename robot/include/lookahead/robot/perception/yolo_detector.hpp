#pragma once
// YOLO (v3 / v3-tiny and other darknet models) through OpenCV's DNN module, as in the thesis
// but without Python: darknet .cfg + .weights + a names file (Debian's `darknet` package
// ships yolov3.cfg, yolov3-tiny.cfg and coco.names; weights are the user's).
//
// Loading checks the files before OpenCV sees them, as support::read_input_file does: a missing
// file is file_not_found; a directory, a device, a FIFO or a file over its cap is bad_file,
// named. The cfg and names files are held to the input cap (256 MiB, LOOKAHEAD_MAX_INPUT_BYTES);
// weights (tens to hundreds of MB) to the larger of kYoloWeightsMaxBytes (1 GiB) and that cap.
// A cfg
// whose [yolo]/[region] `classes=` differs from the names file, or weights whose size does
// not match the cfg, is model_mismatch. Output decoding and non-maximum suppression are
// free functions so they can be tested on synthetic network outputs.
//
// Each row of a darknet output blob is [cx, cy, w, h, objectness, score_0 .. score_{C-1}]
// with coordinates relative to the input image (0..1); the class score OpenCV reports
// already includes the objectness.
//
// Exceptions: PerceptionError when the network cannot be loaded or an image is unusable.

#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/dnn.hpp>

#include "lookahead/robot/perception/detection.hpp"

namespace lookahead::robot::perception {

// The cap on a weights file (YOLOv4 is 245 MB, the largest darknet models under 1 GiB); a
// LOOKAHEAD_MAX_INPUT_BYTES above it raises it.
inline constexpr std::uint64_t kYoloWeightsMaxBytes = 1ull << 30;
std::uint64_t yolo_weights_max_bytes();

struct YoloOptions {
  std::string cfg_path, weights_path, names_path;
  int input_width = 416, input_height = 416;
  float confidence_threshold = 0.15f;  // the thesis used 15 %
  float nms_iou_threshold = 0.45f;
  // Labels kept and the class they stand for; COCO has no basket, its "bowl" is used.
  std::vector<std::pair<std::string, ObjectClass>> class_filter = {
      {"apple", ObjectClass::apple}, {"banana", ObjectClass::banana},
      {"bowl", ObjectClass::basket}};
};

struct RawBox {
  int class_id = 0;
  float confidence = 0.0f;
  cv::Rect2f box;  // pixels of the original image
};

// Candidate boxes of all output blobs above `confidence_threshold` (best class per row).
std::vector<RawBox> decode_yolo_outputs(const std::vector<cv::Mat>& outputs, cv::Size image_size,
                                        float confidence_threshold);

// Greedy per-class non-maximum suppression: indices of the kept boxes, best first.
std::vector<std::size_t> non_maximum_suppression(const std::vector<RawBox>& boxes,
                                                 float iou_threshold);

// Class count declared by the last [yolo] or [region] section of a darknet cfg text, and the
// number of float parameters its convolutional layers need (for checking a weights file).
struct DarknetCfgSummary {
  int classes = -1;
  std::size_t parameter_count = 0;
  int width = 0, height = 0, channels = 3;
};
DarknetCfgSummary summarise_darknet_cfg(const std::string& cfg_text);

class YoloDetector : public Detector {
 public:
  explicit YoloDetector(YoloOptions options);  // loads the network; throws PerceptionError
  std::vector<Detection> detect(const RgbdFrame& frame) const override;
  std::string name() const override { return "yolo"; }
  const std::vector<std::string>& names() const { return names_; }

  // The raw output blobs for a colour image (exposed for tests and benchmarks).
  std::vector<cv::Mat> forward(const cv::Mat& colour) const;

 private:
  YoloOptions options_;
  std::vector<std::string> names_;
  mutable cv::dnn::Net net_;  // cv::dnn::Net::forward is not const
  std::vector<std::string> output_names_;
};

}  // namespace lookahead::robot::perception
