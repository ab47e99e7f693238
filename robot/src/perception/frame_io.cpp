// RGB-D frames from and to image files.
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "image_decoding.hpp"
#include "json_util.hpp"
#include "lookahead/robot/perception/errors.hpp"
#include "lookahead/robot/perception/frame.hpp"
#include "lookahead/support/output_file.hpp"

namespace lookahead::robot::perception {

namespace {

// Through the guarded reader (regular files, size cap), then the header-checked decoder.
cv::Mat read_image(const std::string& path, int flags) {
  return detail::decode_image(detail::read_text_file(path), flags, path);
}

}  // namespace

void write_image_file(const std::string& path, const cv::Mat& image) {
  // Encoded in memory (format from the extension), then written through the checked writer:
  // a full disk is an error, and a reader never sees half an image.
  std::vector<unsigned char> bytes;
  std::string extension = std::filesystem::path(path).extension().string();
  if (extension.empty()) extension = ".png";
  try {
    if (!cv::imencode(extension, image, bytes)) {
      throw PerceptionError(PerceptionErrorKind::bad_value, "cannot encode the image", path);
    }
  } catch (const cv::Exception& error) {
    throw PerceptionError(PerceptionErrorKind::bad_value, error.what(), path);
  }
  try {
    support::write_output_file(
        path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
  } catch (const support::OutputFileError& error) {
    const std::string prefix = "cannot write " + path + ": ";
    throw PerceptionError(PerceptionErrorKind::file_not_found,
                          "cannot write: " + std::string(error.what()).substr(prefix.size()), path);
  }
}

RgbdFrame load_frame(const std::string& colour_path, const std::string& depth_path) {
  RgbdFrame frame;
  frame.colour = read_image(colour_path, cv::IMREAD_COLOR);
  frame.depth = read_image(depth_path, cv::IMREAD_ANYDEPTH | cv::IMREAD_GRAYSCALE);
  if (frame.depth.type() != CV_16UC1) {
    throw PerceptionError(PerceptionErrorKind::bad_file,
                          "depth image must be single-channel 16-bit (depth units, 0 = none)",
                          depth_path);
  }
  return frame;
}

void save_frame(const RgbdFrame& frame, const std::string& colour_path,
                const std::string& depth_path) {
  if (frame.depth.type() != CV_16UC1) {
    throw PerceptionError(PerceptionErrorKind::bad_value, "depth image must be CV_16UC1");
  }
  write_image_file(colour_path, frame.colour);
  write_image_file(depth_path, frame.depth);
}

}  // namespace lookahead::robot::perception
