// libFuzzer entry point for frame images: the header check (PNG IHDR, JPEG SOF) and the
// decoder behind it, as colour and as 16-bit depth. Bad input ends in a PerceptionError.

#include <cstdint>
#include <opencv2/imgcodecs.hpp>
#include <string_view>

#include "image_decoding.hpp"
#include "lookahead/robot/perception/errors.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace perception = lookahead::robot::perception;
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  for (int flags : {int(cv::IMREAD_COLOR), int(cv::IMREAD_ANYDEPTH | cv::IMREAD_GRAYSCALE)}) {
    try {
      perception::detail::decode_image(input, flags, "fuzz.png");
    } catch (const perception::PerceptionError&) {
    }
  }
  return 0;
}
