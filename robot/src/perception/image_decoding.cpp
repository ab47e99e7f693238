#include "image_decoding.hpp"

#include <opencv2/imgcodecs.hpp>

#include "lookahead/robot/perception/errors.hpp"

namespace lookahead::robot::perception::detail {

namespace {

[[noreturn]] void bad(const std::string& origin, const std::string& why) {
  throw PerceptionError(PerceptionErrorKind::bad_file, why, origin);
}

std::uint32_t big_endian(std::string_view bytes, std::size_t at, std::size_t size) {
  std::uint32_t value = 0;
  for (std::size_t k = 0; k < size; ++k) value = (value << 8) | static_cast<unsigned char>(bytes[at + k]);
  return value;
}

// PNG: 8-byte signature, then the IHDR chunk (length 13, "IHDR", width, height, ...).
ImageHeader png_header(std::string_view bytes, const std::string& origin) {
  if (bytes.size() < 24 || bytes.substr(12, 4) != "IHDR") bad(origin, "truncated PNG header (no IHDR)");
  return {ImageHeader::Format::png, big_endian(bytes, 16, 4), big_endian(bytes, 20, 4)};
}

bool is_jpeg_frame_marker(unsigned char marker) {
  // SOF0..SOF15 except DHT (C4), JPG (C8) and DAC (CC).
  return marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
}

// JPEG: walk the marker segments after SOI to the first frame header (SOFn), which holds
// precision (1 byte), height and width (2 bytes each).
ImageHeader jpeg_header(std::string_view bytes, const std::string& origin) {
  std::size_t at = 2;
  while (at + 4 <= bytes.size()) {
    if (static_cast<unsigned char>(bytes[at]) != 0xFF) bad(origin, "malformed JPEG marker");
    const auto marker = static_cast<unsigned char>(bytes[at + 1]);
    if (marker == 0xFF) {  // fill byte
      ++at;
      continue;
    }
    if (marker == 0x01 || (marker >= 0xD0 && marker <= 0xD7)) {  // no length field
      at += 2;
      continue;
    }
    if (marker == 0xDA || marker == 0xD9) break;  // scan data or end before any frame header
    const std::uint32_t length = big_endian(bytes, at + 2, 2);
    if (length < 2) bad(origin, "malformed JPEG segment length");
    if (is_jpeg_frame_marker(marker)) {
      if (at + 9 > bytes.size() || length < 7) break;
      return {ImageHeader::Format::jpeg, big_endian(bytes, at + 7, 2), big_endian(bytes, at + 5, 2)};
    }
    at += 2 + length;
  }
  bad(origin, "JPEG without a frame header");
}

}  // namespace

ImageHeader read_image_header(std::string_view bytes, const std::string& origin) {
  if (bytes.starts_with("\x89PNG\r\n\x1a\n")) return png_header(bytes, origin);
  if (bytes.starts_with("\xFF\xD8")) return jpeg_header(bytes, origin);
  bad(origin, "not a PNG or JPEG image");
}

cv::Mat decode_image(std::string_view bytes, int flags, const std::string& origin) {
  const ImageHeader header = read_image_header(bytes, origin);
  const std::uint64_t pixels = std::uint64_t{header.width} * header.height;
  if (header.width == 0 || header.height == 0) bad(origin, "image header gives no pixels");
  if (pixels > kMaxImagePixels) {
    bad(origin, "image of " + std::to_string(header.width) + " x " + std::to_string(header.height) +
                    " pixels is larger than the limit of " + std::to_string(kMaxImagePixels) +
                    " pixels (refused before decoding)");
  }
  cv::Mat image;
  try {
    const cv::Mat buffer(1, static_cast<int>(bytes.size()), CV_8UC1,
                         const_cast<char*>(bytes.data()));
    image = cv::imdecode(buffer, flags);
  } catch (const cv::Exception& error) {
    bad(origin, error.what());
  }
  if (image.empty()) bad(origin, "not an image OpenCV can read");
  return image;
}

}  // namespace lookahead::robot::perception::detail
