// PLY export of point clouds.
#include <cstring>
#include <sstream>

#include "lookahead/robot/perception/errors.hpp"
#include "lookahead/robot/perception/point_cloud.hpp"
#include "lookahead/support/output_file.hpp"

namespace lookahead::robot::perception {

std::size_t PointCloud::valid_count() const {
  std::size_t count = 0;
  for (std::uint8_t v : valid) count += v != 0;
  return count;
}

void write_ply(const PointCloud& cloud, const std::string& path, PlyFormat format) {
  const std::size_t n = cloud.size();
  if (cloud.y.size() != cloud.x.size() || cloud.z.size() != cloud.x.size() ||
      cloud.valid.size() != n || (!cloud.rgb.empty() && cloud.rgb.size() != n)) {
    throw PerceptionError(PerceptionErrorKind::bad_value, "point cloud arrays differ in length");
  }
  // Built in memory, then written through the checked writer (temporary file renamed into
  // place; a full disk or /dev/full is an error, never a silently truncated cloud).
  std::ostringstream out(std::ios::binary);
  const bool colour = !cloud.rgb.empty();
  const bool binary = format == PlyFormat::binary_little_endian;
  out << "ply\nformat " << (binary ? "binary_little_endian" : "ascii") << " 1.0\n"
      << "comment lookahead perception, metres, depth-camera frame\n"
      << "element vertex " << cloud.valid_count() << "\n"
      << "property float x\nproperty float y\nproperty float z\n";
  if (colour) out << "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  out << "end_header\n";
  for (std::size_t i = 0; i < n; ++i) {
    if (!cloud.valid[i]) continue;
    const auto e = static_cast<Eigen::Index>(i);
    const float xyz[3] = {cloud.x[e], cloud.y[e], cloud.z[e]};
    if (binary) {
      // x86-64 and ARM64 are little-endian, as the header says.
      char bytes[15];
      std::memcpy(bytes, xyz, sizeof(xyz));
      if (colour) std::memcpy(bytes + 12, cloud.rgb[i].data(), 3);
      out.write(bytes, colour ? 15 : 12);
    } else {
      out << xyz[0] << ' ' << xyz[1] << ' ' << xyz[2];
      if (colour) {
        out << ' ' << int(cloud.rgb[i][0]) << ' ' << int(cloud.rgb[i][1]) << ' '
            << int(cloud.rgb[i][2]);
      }
      out << '\n';
    }
  }
  try {
    support::write_output_file(path, out.view());
  } catch (const support::OutputFileError& error) {
    std::string reason = error.what();
    const std::string prefix = "cannot write " + path + ": ";
    if (reason.rfind(prefix, 0) == 0) reason.erase(0, prefix.size());
    throw PerceptionError(PerceptionErrorKind::file_not_found, "cannot write the point cloud: " + reason,
                          path);
  }
}

}  // namespace lookahead::robot::perception
