#pragma once
// A point cloud in structure-of-arrays form (metres), organised like the depth image it came
// from when produced by DepthGeometry::back_project: point i is pixel (i % width, i / width)
// and `valid[i]` is 0 where the sensor had no reading. PLY export for viewers (MeshLab,
// CloudCompare, Open3D), writing only valid points.
//
// Exceptions: PerceptionError, as each function says.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace lookahead::robot::perception {

struct PointCloud {
  int width = 0, height = 0;  // 0 x 0 for an unorganised cloud
  Eigen::ArrayXf x, y, z;
  std::vector<std::uint8_t> valid;                 // one per point
  std::vector<std::array<std::uint8_t, 3>> rgb;    // empty, or one per point (R, G, B)

  std::size_t size() const { return static_cast<std::size_t>(x.size()); }
  std::size_t valid_count() const;
};

enum class PlyFormat { binary_little_endian, ascii };

// Writes the valid points as a PLY file (x, y, z float, and red, green, blue when the cloud
// has colours). Throws PerceptionError(file_not_found) when the file cannot be written.
void write_ply(const PointCloud& cloud, const std::string& path,
               PlyFormat format = PlyFormat::binary_little_endian);

}  // namespace lookahead::robot::perception
