#pragma once
// RGB-D frames: an 8-bit BGR colour image and a 16-bit depth image in calibration units
// (millimetres by default; 0 = no reading). Frames come from image files (PNG/JPEG colour,
// 16-bit PNG depth), from the synthetic renderer (renderer.hpp) or, in builds with
// libfreenect, from a Kinect v1.
//
// Exceptions: PerceptionError, as each function says.

#include <opencv2/core.hpp>
#include <string>

namespace lookahead::robot::perception {

struct RgbdFrame {
  cv::Mat colour;  // CV_8UC3, BGR
  cv::Mat depth;   // CV_16UC1, depth units (see RgbdCalibration::depth_unit_m), 0 = none
};

// Loads a colour image (PNG or JPEG) and a 16-bit depth PNG through the guarded reader.
// Throws PerceptionError: file_not_found for a missing file, bad_file for a device or
// directory, an image whose header announces more than 67 Mpx (refused before decoding), an
// unreadable image or a depth image that is not single-channel 16-bit.
RgbdFrame load_frame(const std::string& colour_path, const std::string& depth_path);

// Writes colour (format from the extension) and depth (16-bit PNG).
void save_frame(const RgbdFrame& frame, const std::string& colour_path,
                const std::string& depth_path);

// Encodes one image in the format of the path's extension (PNG when it has none) and writes it
// through the checked writer: a temporary beside the target, renamed when complete. Throws
// PerceptionError naming the file when encoding or writing fails (a full disk included).
void write_image_file(const std::string& path, const cv::Mat& image);

// True when this build has libfreenect (LOOKAHEAD_HAVE_FREENECT at configure time).
bool kinect_available();

// Grabs one registered frame (colour in the depth frame, depth in millimetres) from Kinect
// number `index` through libfreenect's synchronous API. Throws PerceptionError(unavailable)
// in builds without libfreenect and PerceptionError(bad_file) when no device answers.
RgbdFrame grab_kinect_frame(int index = 0);

}  // namespace lookahead::robot::perception
