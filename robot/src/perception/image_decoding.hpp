#pragma once
// Decoding image files from outside with the size checked before the decoder runs.
//
// A compressed image can be tiny and huge at once (a 0.9 MB PNG of 30000 x 30000 pixels
// decodes to 2.7 GB), so the dimensions are read from the file's own header (PNG IHDR, JPEG
// SOF) and anything above kMaxImagePixels is refused before OpenCV allocates. Only PNG and
// JPEG are accepted: the formats frames come in, and the ones whose headers are checked here.
// OpenCV's own guard, OPENCV_IO_MAX_IMAGE_PIXELS, is read once when its library loads, so it
// can only be set in the environment of the process; this check does not depend on it.

#include <cstdint>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <string_view>

namespace lookahead::robot::perception::detail {

// 8192 x 8192: far above any RGB-D frame, 200 MB decoded as 8-bit BGR.
inline constexpr std::uint64_t kMaxImagePixels = 1ull << 26;

struct ImageHeader {
  enum class Format { png, jpeg } format;
  std::uint32_t width = 0;
  std::uint32_t height = 0;
};

// The format and dimensions from the first bytes of an image file; throws PerceptionError
// (bad_file, naming `origin`) for another format or a truncated or malformed header.
ImageHeader read_image_header(std::string_view bytes, const std::string& origin);

// Checks the header, then decodes with cv::imdecode `flags`; throws PerceptionError(bad_file)
// for a header over kMaxImagePixels or data OpenCV cannot decode.
cv::Mat decode_image(std::string_view bytes, int flags, const std::string& origin);

}  // namespace lookahead::robot::perception::detail
