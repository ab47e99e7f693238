// Sphere, tube and open-cylinder models of apples, bananas and the basket.
#include "lookahead/robot/perception/shape_models.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace lookahead::robot::perception {

namespace {

double percentile(std::vector<double> values, double share) {
  if (values.empty()) return 0.0;
  const auto k = static_cast<std::ptrdiff_t>(share * double(values.size() - 1));
  std::nth_element(values.begin(), values.begin() + k, values.end());
  return values[std::size_t(k)];
}

double colour_score(double share, const ShapeModelOptions& options) {
  return std::min(1.0, share / options.full_colour_share);
}

}  // namespace

double range_score(double value, double low, double high, double tolerance) {
  if (value < low) return std::max(0.0, 1.0 - (low - value) / (tolerance * low));
  if (value > high) return std::max(0.0, 1.0 - (value - high) / (tolerance * high));
  return 1.0;
}

PlaneFrame::PlaneFrame(const SupportPlane& plane) : normal(plane.normal.normalized()) {
  origin = -plane.offset * normal;
  const Eigen::Vector3d helper =
      std::abs(normal.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  e1 = normal.cross(helper).normalized();
  e2 = normal.cross(e1);
}

PartMeasure measure_part(const TabletopPart& part, const cv::Mat& depth, const cv::Mat& height,
                         const cv::Mat& colour_classes, const DepthGeometry& geometry,
                         const PlaneFrame& frame, const ShapeModelOptions& options) {
  PartMeasure m;
  const double unit = geometry.calibration().depth_unit_m;
  const int stride = std::max(1, int(std::lround(std::sqrt(double(part.pixels) / options.max_fit_points))));
  std::vector<double> depths;
  for (int v = 0; v < part.box.height; v += stride) {
    const auto* mask = part.mask.ptr<std::uint8_t>(v);
    const int y = part.box.y + v;
    for (int u = 0; u < part.box.width; u += stride) {
      const int x = part.box.x + u;
      const std::uint16_t d = depth.at<std::uint16_t>(y, x);
      if (!mask[u] || d == 0) continue;
      const double z = d * unit;
      const Eigen::Index i = Eigen::Index(y) * geometry.width() + x;
      const Eigen::Vector3d p(geometry.ray_x()[i] * z, geometry.ray_y()[i] * z, z);
      m.points.push_back(p);
      m.foot.emplace_back((p - frame.origin).dot(frame.e1), (p - frame.origin).dot(frame.e2));
      m.height.push_back(height.at<float>(y, x));
      depths.push_back(z);
    }
  }
  if (m.points.empty()) return m;
  m.top_m = percentile(m.height, 0.95);
  m.median_depth_m = percentile(depths, 0.5);
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& q : m.foot) mean += q;
  mean /= double(m.foot.size());
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (const auto& q : m.foot) scatter += (q - mean) * (q - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(scatter);
  m.major_axis = solver.eigenvectors().col(1);
  const Eigen::Vector2d minor(-m.major_axis.y(), m.major_axis.x());
  std::vector<double> along, across;
  for (const auto& q : m.foot) {
    along.push_back(q.dot(m.major_axis));
    across.push_back(q.dot(minor));
  }
  m.length_m = percentile(along, 0.98) - percentile(along, 0.02);
  m.width_m = percentile(across, 0.98) - percentile(across, 0.02);
  if (!colour_classes.empty()) m.colours = colour_shares(colour_classes(part.box), part.mask);
  return m;
}

namespace {

// Gauss-Newton for a sphere of radius r whose centre is r above the plane at foot c, over
// points in the plane's orthonormal frame (foot, height), so the residuals need no change of
// frame per iteration. Returns the residuals' RMS.
double fit_sphere_on_plane(const std::vector<Eigen::Vector3d>& local, Eigen::Vector2d& c, double& r) {
  double rms = 0;
  for (int iteration = 0; iteration < 12; ++iteration) {
    Eigen::Matrix3d jtj = Eigen::Matrix3d::Zero();
    Eigen::Vector3d jtr = Eigen::Vector3d::Zero();
    const Eigen::Vector3d centre(c.x(), c.y(), r);
    double sum = 0;
    for (const auto& q : local) {
      const Eigen::Vector3d d = q - centre;
      const double norm = std::max(d.norm(), 1e-9);
      const double residual = norm - r;
      const Eigen::Vector3d j = -d / norm - Eigen::Vector3d::UnitZ();
      jtj += j * j.transpose();
      jtr += j * residual;
      sum += residual * residual;
    }
    rms = std::sqrt(sum / double(local.size()));
    const Eigen::Vector3d step = jtj.ldlt().solve(-jtr);
    c += step.head<2>();
    r = std::clamp(r + step.z(), 0.01, 0.1);
    if (step.norm() < 1e-5) break;
  }
  return rms;
}

}  // namespace

// Sphere resting on the plane: unknowns (foot x, foot y, radius), centre = foot + r * normal.
ModelFit fit_apple(const PartMeasure& m, const PlaneFrame& frame, const ShapeModelOptions& options) {
  ModelFit fit;
  fit.object_class = ObjectClass::apple;
  if (m.points.size() < 10) return fit;
  const double lo = options.apple_radius_min_m, hi = options.apple_radius_max_m;
  // The top must be a sphere's and the footprint no wider than one, whatever the fit gives.
  const double measured_score = range_score(m.top_m / 2.0, lo, hi, options.tolerance) *
                                range_score(m.length_m, 0.0, 2.0 * hi * 1.2, options.tolerance);
  const auto& s = m.colours;
  fit.colour_score = colour_score(s[1] + s[2] + s[3], options);
  if (measured_score == 0 || fit.colour_score == 0) return fit;  // not an apple at any fit
  double r = std::clamp(m.top_m / 2.0, 0.01, 0.1);
  std::vector<double> xs, ys;
  for (const auto& q : m.foot) {
    xs.push_back(q.x());
    ys.push_back(q.y());
  }
  Eigen::Vector2d c(percentile(xs, 0.5), percentile(ys, 0.5));
  if (c.norm() > 1e-6) c += 0.5 * r * c.normalized();  // the visible side faces the camera
  std::vector<Eigen::Vector3d> local;
  local.reserve(m.points.size());
  for (const auto& p : m.points) {
    const Eigen::Vector3d d = p - frame.origin;
    local.emplace_back(d.dot(frame.e1), d.dot(frame.e2), d.dot(frame.normal));
  }
  const double rms = fit_sphere_on_plane(local, c, r);
  fit.centre_camera = frame.point(c, r);
  fit.size_m = r;
  const double noise = 0.006 + 2.0 * kinect_depth_sigma(m.median_depth_m);
  const double residual_score = 1.0 / (1.0 + (rms / noise) * (rms / noise));
  fit.shape_score = range_score(r, lo, hi, options.tolerance) * measured_score * residual_score;
  return fit;
}

double typical_banana_chord_m(const ShapeModelOptions& options) {
  const double arc = 0.5 * (options.banana_length_min_m + options.banana_length_max_m);
  const double bend = options.banana_bend_radius_m;
  return 2.0 * bend * std::sin(arc / (2.0 * bend));
}

ModelFit fit_banana(const PartMeasure& m, const PlaneFrame& frame, const ShapeModelOptions& options,
                    const Eigen::Vector2d* cut_at, double min_visible_share) {
  ModelFit fit;
  fit.object_class = ObjectClass::banana;
  if (m.points.size() < 10) return fit;
  const double rho = std::clamp(m.top_m / 2.0, 0.01, 0.04);
  const Eigen::Vector2d a = m.major_axis;
  const Eigen::Vector2d w(-a.y(), a.x());
  std::vector<double> along, across;
  for (std::size_t i = 0; i < m.foot.size(); ++i) {
    // Back onto the centre line: a point at height h of a tube of radius rho lies
    // sqrt(rho^2 - (h - rho)^2) from its axis, on the side facing the camera.
    const double dh = m.height[i] - rho;
    const double s = std::sqrt(std::max(0.0, rho * rho - dh * dh));
    const Eigen::Vector2d q = m.foot[i] + (w.dot(m.foot[i]) >= 0 ? s : -s) * w;
    along.push_back(q.dot(a));
    across.push_back(q.dot(w));
  }
  const double t_lo = percentile(along, 0.02), t_hi = percentile(along, 0.98);
  double middle = (t_lo + t_hi) / 2.0;
  if (cut_at != nullptr) {
    // A typical banana's extent along its chord: the chord of its centre line and the tips,
    // which taper (half a tube radius beyond the line at each end, not a full one).
    const double typical = typical_banana_chord_m(options) + rho;
    const double half = 0.5 * typical;
    const double cut = cut_at->dot(a);
    middle = std::abs(t_lo - cut) > std::abs(t_hi - cut) ? t_lo + half : t_hi - half;
  }
  std::vector<double> near_middle;
  for (std::size_t i = 0; i < along.size(); ++i) {
    if (std::abs(along[i] - middle) < 0.025) near_middle.push_back(across[i]);
  }
  const double offset = percentile(near_middle.empty() ? across : near_middle, 0.5);
  fit.centre_camera = frame.point(middle * a + offset * w, rho);
  fit.axis_camera = (a.x() * frame.e1 + a.y() * frame.e2).normalized();
  // Extent along the axis: the chord plus the rounded tips; a partly hidden banana is shorter.
  const double chord = std::max(0.0, (t_hi - t_lo) - 2.0 * rho);
  fit.size_m = chord;
  fit.shape_score = range_score(2.0 * rho, options.banana_thickness_min_m,
                                options.banana_thickness_max_m, options.tolerance) *
                    range_score(chord, min_visible_share * options.banana_length_min_m,
                                options.banana_length_max_m, options.tolerance) *
                    range_score(m.width_m, 0.5 * options.banana_thickness_min_m,
                                2.0 * options.banana_thickness_max_m - 0.015, options.tolerance);
  const auto& s = m.colours;
  fit.colour_score = colour_score(s[3] + 0.5 * s[2], options);
  return fit;
}

// Kasa's algebraic circle fit over the walls' feet: x^2 + y^2 + D x + E y + F = 0.
std::optional<ModelFit> fit_basket(const std::vector<const PartMeasure*>& walls, const PlaneFrame& frame,
                                   const ShapeModelOptions& options) {
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Vector3d atb = Eigen::Vector3d::Zero();
  double top = 0, blue = 0, total = 0;
  for (const PartMeasure* m : walls) {
    for (const auto& q : m->foot) {
      const Eigen::Vector3d row(q.x(), q.y(), 1.0);
      ata += row * row.transpose();
      atb += row * -(q.squaredNorm());
    }
    top = std::max(top, m->top_m);
    blue += m->colours[4] * double(m->foot.size());
    total += double(m->foot.size());
  }
  if (total < 20) return std::nullopt;
  const Eigen::Vector3d s = ata.ldlt().solve(atb);
  const Eigen::Vector2d c(-s.x() / 2.0, -s.y() / 2.0);
  const double r2 = c.squaredNorm() - s.z();
  if (!(r2 > 0)) return std::nullopt;
  const double r = std::sqrt(r2);
  double sum = 0;
  for (const PartMeasure* m : walls) {
    for (const auto& q : m->foot) sum += std::pow((q - c).norm() - r, 2);
  }
  const double rms = std::sqrt(sum / total);
  ModelFit fit;
  fit.object_class = ObjectClass::basket;
  fit.size_m = r;
  fit.centre_camera = frame.point(c, top / 2.0);
  fit.shape_score = range_score(r, options.basket_radius_min_m, options.basket_radius_max_m, options.tolerance) *
                    (1.0 / (1.0 + std::pow(rms / 0.015, 2)));
  // The shape alone makes a basket; its usual colour makes it surer.
  fit.colour_score = 0.6 + 0.4 * colour_score(blue / total, options);
  return fit;
}

}  // namespace lookahead::robot::perception
