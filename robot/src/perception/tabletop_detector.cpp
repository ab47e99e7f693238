// Detections from the tabletop segmentation and the shape models.
#include "lookahead/robot/perception/tabletop_detector.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include <Eigen/Eigenvalues>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "hidden_gap.hpp"
#include "kmeans_1d.hpp"
#include "lookahead/robot/perception/fruit_colours.hpp"

namespace lookahead::robot::perception {

struct TabletopDetector::Candidate {
  TabletopPart part;
  PartMeasure measure;
  ModelFit fit;
};

TabletopDetector::TabletopDetector(const RgbdCalibration& calibration, TabletopDetectorOptions options)
    : segmenter_(calibration, options.segmentation), options_(options), colour_([&] {
        ColorDetectorOptions colour = options.colour;
        colour.depth_unit_m = calibration.depth_unit_m;
        return colour;
      }()) {}

namespace {

ModelFit best_fit(const PartMeasure& measure, const PlaneFrame& frame, const ShapeModelOptions& options) {
  const ModelFit apple = fit_apple(measure, frame, options);
  const ModelFit banana = fit_banana(measure, frame, options);
  return apple.confidence() >= banana.confidence() ? apple : banana;
}

Eigen::Vector2d mean_foot(const PartMeasure& m) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (const auto& q : m.foot) sum += q;
  return m.foot.empty() ? sum : Eigen::Vector2d(sum / double(m.foot.size()));
}

// The numbers of pieces a part may hold several fruit of its colour in: longer than one (end
// to end), wider than one (side by side, or two at an angle, which is wide too), larger than
// one apple. Every count from two up to the size's estimate (at most kMaxPieces) is tried,
// since a bent pair's extent overstates its count; the best-fitting cut wins.
constexpr int kMaxPieces = 4;

void add_counts(std::vector<int>& counts, double estimate) {
  const int most = std::clamp(int(std::lround(estimate)), 2, kMaxPieces);
  for (int count = 2; count <= most; ++count) {
    if (std::find(counts.begin(), counts.end(), count) == counts.end()) counts.push_back(count);
  }
}

std::vector<int> piece_counts(const PartMeasure& m, const ShapeModelOptions& options) {
  std::vector<int> counts;
  const double yellow = m.colours[3], apple = m.colours[1] + m.colours[2];
  // No piece of a part without fruit colours (a basket's wall) can score as fruit.
  if (yellow + apple == 0) return counts;
  if (yellow >= apple) {
    const double one = options.banana_length_max_m + options.banana_thickness_max_m;
    if (m.length_m > one) add_counts(counts, m.length_m / (0.8 * one));
    // One curved banana is its thickness plus its bend's sagitta wide.
    const double wide = 2.0 * options.banana_thickness_max_m - 0.015;
    if (m.width_m > wide) add_counts(counts, m.width_m / (0.5 * wide));
  } else if (const double one = 2.0 * options.apple_radius_max_m; m.length_m > 1.5 * one) {
    add_counts(counts, m.length_m / (1.1 * one));
  }
  std::sort(counts.begin(), counts.end());
  return counts;
}

// k-segments clustering: each piece is a straight segment (centroid, principal direction,
// extent); pixels go to the nearest segment. Fruit lying crossed or at different angles are
// separated along their own axes rather than at the middle of the blob.
struct Segment {
  double cx = 0, cy = 0, ux = 1, uy = 0, low = 0, high = 0;
  double squared_distance(double x, double y) const {
    const double dx = x - cx, dy = y - cy;
    const double t = std::clamp(dx * ux + dy * uy, low, high);
    const double ex = dx - t * ux, ey = dy - t * uy;
    return ex * ex + ey * ey;
  }
  bool operator==(const Segment&) const = default;
};

// A blob's pixels, a grid subsample of them that the segments are fitted to (a few hundred
// pixels place a fruit's axis as well as thousands), and the direction of its principal axis.
struct BlobPixels {
  std::vector<cv::Point> pixels;
  std::vector<double> x, y;  // the subsample
  double major = 0;
  static constexpr double kSampleTarget = 1000;
  explicit BlobPixels(const cv::Mat& mask) {
    cv::findNonZero(mask, pixels);
    const cv::Moments moments = cv::moments(mask, true);
    major = 0.5 * std::atan2(2.0 * moments.mu11, moments.mu20 - moments.mu02);
    const int stride = std::max(1, int(std::lround(std::sqrt(double(pixels.size()) / kSampleTarget))));
    for (const cv::Point& p : pixels) {
      if (p.x % stride != 0 || p.y % stride != 0) continue;
      x.push_back(p.x);
      y.push_back(p.y);
    }
  }
};

// Each label's segment from the subsample's labels, in two passes (moments, then extents);
// false when a label has fewer than three pixels.
bool fit_segments(const BlobPixels& blob, const std::vector<int>& labels, std::vector<Segment>& segments) {
  const std::size_t k = segments.size();
  struct Moments {
    double n = 0, x = 0, y = 0, xx = 0, xy = 0, yy = 0;
  };
  std::vector<Moments> sums(k);
  for (std::size_t i = 0; i < blob.x.size(); ++i) {
    Moments& m = sums[std::size_t(labels[i])];
    const double x = blob.x[i], y = blob.y[i];
    m.n += 1;
    m.x += x;
    m.y += y;
    m.xx += x * x;
    m.xy += x * y;
    m.yy += y * y;
  }
  for (std::size_t j = 0; j < k; ++j) {
    const Moments& m = sums[j];
    if (m.n < 3) return false;
    Segment& s = segments[j];
    s.cx = m.x / m.n;
    s.cy = m.y / m.n;
    Eigen::Matrix2d scatter;
    scatter << m.xx - m.n * s.cx * s.cx, m.xy - m.n * s.cx * s.cy, m.xy - m.n * s.cx * s.cy,
        m.yy - m.n * s.cy * s.cy;
    const Eigen::Vector2d u = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(scatter).eigenvectors().col(1);
    s.ux = u.x();
    s.uy = u.y();
    s.low = s.high = 0;
  }
  for (std::size_t i = 0; i < blob.x.size(); ++i) {
    Segment& s = segments[std::size_t(labels[i])];
    const double t = (blob.x[i] - s.cx) * s.ux + (blob.y[i] - s.cy) * s.uy;
    s.low = std::min(s.low, t);
    s.high = std::max(s.high, t);
  }
  return true;
}

int nearest_segment(const std::vector<Segment>& segments, double x, double y, double& distance) {
  int nearest = 0;
  distance = segments[0].squared_distance(x, y);
  for (std::size_t j = 1; j < segments.size(); ++j) {
    const double d = segments[j].squared_distance(x, y);
    if (d < distance) {
      distance = d;
      nearest = int(j);
    }
  }
  return nearest;
}

// Lloyd's iterations on the subsample from `labels` (the subsample's). Returns the segments
// the final labels were assigned to, none when a segment lost its pixels.
std::vector<Segment> refine_as_segments(const BlobPixels& blob, int k, std::vector<int>& labels) {
  std::vector<Segment> segments(static_cast<std::size_t>(k));
  for (int iteration = 0; iteration < 8; ++iteration) {
    if (!fit_segments(blob, labels, segments)) return {};
    bool changed = false;
    for (std::size_t i = 0; i < blob.x.size(); ++i) {
      double distance = 0;
      const int nearest = nearest_segment(segments, blob.x[i], blob.y[i], distance);
      changed |= labels[i] != nearest;
      labels[i] = nearest;
    }
    if (!changed) break;  // converged: the segments would come out the same
  }
  return segments;
}

// The directions a blob's cut may start from: its principal axis in the image and turns of it
// by 180 / kCutStarts degrees.
constexpr int kCutStarts = 6;
constexpr std::array<int, kCutStarts> kStartOrder = {0, 3, 1, 5, 2, 4};
constexpr double kPerfectFit = 1.0 - 1e-6;

// One blob's subsample cut into k pieces: k-means on the coordinate along start direction
// `start`, refined as k segments. Fruit end to end, side by side or at an angle each need
// another start; the caller keeps the start whose pieces fit their models best. Returns the
// segments, none when one lost its pixels.
std::vector<Segment> cut_subsample(const BlobPixels& blob, int count, int start) {
  if (int(blob.x.size()) < 3 * count) return {};
  const double angle = blob.major + start * std::numbers::pi / kCutStarts;
  const double cos_a = std::cos(angle), sin_a = std::sin(angle);
  std::vector<float> coordinate(blob.x.size());
  for (std::size_t i = 0; i < blob.x.size(); ++i) coordinate[i] = float(cos_a * blob.x[i] + sin_a * blob.y[i]);
  std::vector<int> labels = detail::kmeans_1d(coordinate, count);
  return refine_as_segments(blob, count, labels);
}

// The pieces of a cut: every pixel of the blob goes to its nearest segment. Returns the pieces
// and the pixels' squared distances to their segments.
std::pair<std::vector<TabletopPart>, double> cut_pieces(const TabletopPart& part, const BlobPixels& blob,
                                                        const std::vector<Segment>& segments) {
  const std::vector<cv::Point>& pixels = blob.pixels;
  const std::size_t count = segments.size();
  std::vector<int> labels(pixels.size());
  std::vector<int> pixels_in_piece(count, 0);
  double objective = 0;
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    double distance = 0;
    labels[i] = nearest_segment(segments, pixels[i].x, pixels[i].y, distance);
    ++pixels_in_piece[std::size_t(labels[i])];
    objective += distance;
  }
  std::vector<TabletopPart> pieces;
  for (std::size_t j = 0; j < count; ++j) {
    if (pixels_in_piece[j] == 0) continue;
    cv::Mat mask = cv::Mat::zeros(part.mask.size(), CV_8UC1);
    for (std::size_t i = 0; i < pixels.size(); ++i) {
      if (labels[i] == int(j)) mask.at<std::uint8_t>(pixels[i]) = 255;
    }
    const cv::Rect inner = cv::boundingRect(mask);
    pieces.push_back(
        TabletopPart{inner + part.box.tl(), mask(inner).clone(), pixels_in_piece[j], part.blob});
  }
  return {std::move(pieces), objective};
}

// Where piece `a` touches piece `b`: the mean of a's feet within 1 cm of the closest approach
// (every fourth point of each, plenty at a few millimetres a pixel), and that distance. Fruit
// side by side touch along their length, so the mean lies near a's middle; fruit end to end
// touch at an end.
std::pair<double, Eigen::Vector2d> contact(const PartMeasure& a, const PartMeasure& b) {
  constexpr std::size_t kStep = 4;
  constexpr double kBand = 0.01;
  std::vector<double> distance;
  double closest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < a.foot.size(); i += kStep) {
    double d = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < b.foot.size(); j += kStep) d = std::min(d, (a.foot[i] - b.foot[j]).norm());
    distance.push_back(d);
    closest = std::min(closest, d);
  }
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  int count = 0;
  for (std::size_t k = 0; k < distance.size(); ++k) {
    if (distance[k] > closest + kBand) continue;
    sum += a.foot[k * kStep];
    ++count;
  }
  return {closest, count ? Eigen::Vector2d(sum / count) : sum};
}

// A banana that touches its neighbour at one of its ends (fruit end to end, in a line or at an
// angle) may have lost or gained pixels at that end in the cut: its middle is measured from
// its free end instead. One touched at its side (side by side) keeps its fit.
template <typename Piece>  // a TabletopDetector::Candidate: measure, fit
void refit_bananas_cut_at_an_end(std::vector<Piece>& pieces, const PlaneFrame& plane,
                                 const ShapeModelOptions& options) {
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    if (pieces[i].fit.object_class != ObjectClass::banana) continue;
    const PartMeasure& own = pieces[i].measure;
    double nearest = std::numeric_limits<double>::infinity();
    Eigen::Vector2d touch = Eigen::Vector2d::Zero();
    for (std::size_t j = 0; j < pieces.size(); ++j) {
      if (j == i) continue;
      const auto [distance, at] = contact(own, pieces[j].measure);
      if (distance < nearest) {
        nearest = distance;
        touch = at;
      }
    }
    if (!std::isfinite(nearest)) continue;
    const double along = (touch - mean_foot(own)).dot(own.major_axis);
    if (std::abs(along) >= 0.25 * own.length_m) {
      pieces[i].fit = fit_banana(own, plane, options, &touch);
    }
  }
}

Eigen::Vector3d median_point(std::vector<Eigen::Vector3d> points) {
  if (points.empty()) return Eigen::Vector3d::Zero();
  Eigen::Vector3d median;
  for (int axis = 0; axis < 3; ++axis) {
    auto middle = points.begin() + std::ptrdiff_t(points.size() / 2);
    std::nth_element(
        points.begin(), middle, points.end(),
        [axis](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return a[axis] < b[axis]; });
    median[axis] = (*middle)[axis];
  }
  return median;
}

Detection make_detection(const ModelFit& fit, const cv::Rect& box, const cv::Mat& mask) {
  Detection d;
  d.object_class = fit.object_class;
  d.label = to_string(fit.object_class);
  d.confidence = float(std::clamp(fit.confidence(), 0.0, 1.0));
  d.box = box;
  d.mask = mask;
  d.on_support_plane = true;
  d.has_model_centre = true;
  d.centre_camera = fit.centre_camera;
  d.axis_camera = fit.axis_camera;
  return d;
}

}  // namespace

// One part as it is, or cut into the pieces that fit their models best. A cut is kept when
// its pieces fit better than the whole did; of cuts that fit equally well, the one into fewer
// pieces, then the one whose segments fit the pixels closest.
std::vector<TabletopDetector::Candidate> TabletopDetector::fit_part(
    const TabletopPart& part, const RgbdFrame& frame, const TabletopSegmentation& segmentation,
    const cv::Mat& colour_classes) const {
  const PlaneFrame plane(segmentation.plane);
  const DepthGeometry& geometry = segmenter_.geometry();
  PartMeasure measure = measure_part(part, frame.depth, segmentation.height, colour_classes, geometry,
                                     plane, options_.models);
  const ModelFit fit = best_fit(measure, plane, options_.models);
  std::vector<Candidate> best;
  double best_score = fit.confidence(), best_objective = 0;
  const std::vector<int> counts = piece_counts(measure, options_.models);
  const std::optional<BlobPixels> blob =
      counts.empty() ? std::nullopt : std::optional<BlobPixels>(BlobPixels(part.mask));
  for (const int count : counts) {
    if (best_score >= kPerfectFit) break;  // no cut into more pieces can beat it
    std::vector<std::vector<Segment>> tried;  // starts that converge to one cut are fitted once
    for (std::size_t order = 0; order < kStartOrder.size(); ++order) {
      // Along and across the blob first; the turned starts only when neither fits perfectly.
      if (order == 2 && best_score >= kPerfectFit) break;
      std::vector<Segment> segments = cut_subsample(*blob, count, kStartOrder[order]);
      if (segments.empty() || std::find(tried.begin(), tried.end(), segments) != tried.end()) continue;
      auto [cut, objective] = cut_pieces(part, *blob, segments);
      tried.push_back(std::move(segments));
      std::vector<Candidate> pieces;
      for (TabletopPart& piece : cut) {
        PartMeasure m = measure_part(piece, frame.depth, segmentation.height, colour_classes, geometry,
                                     plane, options_.models);
        const ModelFit f = best_fit(m, plane, options_.models);
        pieces.push_back(Candidate{std::move(piece), std::move(m), f});
      }
      if (pieces.size() < 2) continue;
      refit_bananas_cut_at_an_end(pieces, plane, options_.models);
      double sum = 0;
      for (const Candidate& piece : pieces) sum += piece.fit.confidence();
      const double score = sum / double(pieces.size());
      const bool tie = std::abs(score - best_score) < 1e-6 && best.size() == pieces.size();
      if ((score > best_score + 1e-6) || (tie && objective < best_objective)) {
        best_score = score;
        best_objective = objective;
        best = std::move(pieces);
      }
    }
  }
  if (best.empty()) best.push_back(Candidate{part, std::move(measure), fit});
  return best;
}

// The parts are fitted in parallel (each on its own; the order of the result is the parts').
std::vector<TabletopDetector::Candidate> TabletopDetector::fit_parts(
    const RgbdFrame& frame, const TabletopSegmentation& segmentation, const cv::Mat& colour_classes) const {
  std::vector<std::vector<Candidate>> per_part(segmentation.parts.size());
  cv::parallel_for_(cv::Range(0, int(per_part.size())), [&](const cv::Range& range) {
    for (int i = range.start; i < range.end; ++i) {
      per_part[std::size_t(i)] = fit_part(segmentation.parts[std::size_t(i)], frame, segmentation, colour_classes);
    }
  });
  std::vector<Candidate> candidates;
  for (std::vector<Candidate>& pieces : per_part) {
    for (Candidate& piece : pieces) candidates.push_back(std::move(piece));
  }
  return candidates;
}

namespace {

bool banana_coloured(const PartMeasure& m) { return m.colours[3] > m.colours[1] + m.colours[2]; }

}  // namespace

// A banana behind a nearer object (an apple lying across it) shows as separate pieces, each
// too short for a banana. Two banana-coloured pieces, one of them not confidently fruit, that
// touch or whose gap is hidden by something nearer become one part when that part fits a
// banana at least as well as either piece did.
void TabletopDetector::join_pieces_behind(std::vector<Candidate>& candidates, const RgbdFrame& frame,
                                          const TabletopSegmentation& segmentation,
                                          const cv::Mat& colour_classes) const {
  const PlaneFrame plane(segmentation.plane);
  const double unit = segmenter_.geometry().calibration().depth_unit_m;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    for (std::size_t j = i + 1; j < candidates.size(); ++j) {
      const Candidate& a = candidates[i];
      const Candidate& b = candidates[j];
      if (!banana_coloured(a.measure) || !banana_coloured(b.measure)) continue;
      if (std::min(a.fit.confidence(), b.fit.confidence()) >= options_.min_confidence) continue;
      if (!detail::parts_joined_behind(a.part, a.measure.median_depth_m, b.part,
                                        b.measure.median_depth_m, frame.depth, unit))
        continue;
      TabletopPart joined = detail::merge_parts(a.part, b.part);
      PartMeasure m = measure_part(joined, frame.depth, segmentation.height, colour_classes,
                                   segmenter_.geometry(), plane, options_.models);
      const ModelFit fit = fit_banana(m, plane, options_.models);
      const double before = std::max(a.fit.confidence(), b.fit.confidence());
      if (fit.confidence() < options_.min_confidence || fit.confidence() < before) continue;
      candidates[i] = Candidate{std::move(joined), std::move(m), fit};
      candidates.erase(candidates.begin() + std::ptrdiff_t(j));
      j = i;  // the joined part may take a third piece
    }
  }
}

namespace {

// True when a pixel of `a` is 8-adjacent to one of `b`.
bool touching(const TabletopPart& a, const TabletopPart& b) {
  const cv::Rect grown(a.box.x - 1, a.box.y - 1, a.box.width + 2, a.box.height + 2);
  const cv::Rect common = grown & b.box;
  if (common.area() == 0) return false;
  cv::Mat a_grown = cv::Mat::zeros(grown.size(), CV_8UC1);
  a.mask.copyTo(a_grown(cv::Rect(1, 1, a.box.width, a.box.height)));
  cv::dilate(a_grown, a_grown, cv::Mat());
  const cv::Mat near_a = a_grown(cv::Rect(common.tl() - grown.tl(), common.size()));
  const cv::Mat in_b = b.mask(cv::Rect(common.tl() - b.box.tl(), common.size()));
  return cv::countNonZero(near_a & in_b) > 0;
}

// A piece may join a fruit of `object_class` if it already fits one of that class or if its
// colours do not say another fruit (a banana's end behind an apple stays out of the apple).
template <typename Piece>  // a TabletopDetector::Candidate: measure, fit
bool may_join(const Piece& piece, ObjectClass object_class) {
  if (piece.fit.object_class == object_class && piece.fit.confidence() > 0) return true;
  return (object_class == ObjectClass::banana) == banana_coloured(piece.measure);
}

// Two apple fits whose spheres would overlap by more than a centimetre: one apple in two pieces.
bool overlapping_apples(const ModelFit& a, const ModelFit& b) {
  constexpr double kOverlap = 0.01;
  return a.object_class == ObjectClass::apple && b.object_class == ObjectClass::apple &&
         a.confidence() > 0 && b.confidence() > 0 &&
         (a.centre_camera - b.centre_camera).norm() < a.size_m + b.size_m - kOverlap;
}

}  // namespace

// The segmenter splits a blob by colour before any model is fitted, so one fruit whose colour
// straddles two classes (a yellow-green apple, a highlight) can come out as touching pieces.
// Two touching pieces of one blob become one part again when that part fits one fruit better
// than the pieces do on average (the test that a cut in fit_part must pass, the other way), or
// when both fit apples whose spheres would overlap.
void TabletopDetector::merge_oversplit(std::vector<Candidate>& candidates, const RgbdFrame& frame,
                                       const TabletopSegmentation& segmentation,
                                       const cv::Mat& colour_classes) const {
  const PlaneFrame plane(segmentation.plane);
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    for (std::size_t j = i + 1; j < candidates.size(); ++j) {
      const Candidate& a = candidates[i];
      const Candidate& b = candidates[j];
      if (a.part.blob == 0 || a.part.blob != b.part.blob || !touching(a.part, b.part)) continue;
      TabletopPart joined = detail::merge_parts(a.part, b.part);
      PartMeasure m = measure_part(joined, frame.depth, segmentation.height, colour_classes,
                                   segmenter_.geometry(), plane, options_.models);
      const ModelFit fit = best_fit(m, plane, options_.models);
      const double pieces = 0.5 * (a.fit.confidence() + b.fit.confidence());
      const bool better = fit.confidence() > pieces + 1e-6 || overlapping_apples(a.fit, b.fit);
      if (fit.confidence() < options_.min_confidence || !better || !may_join(a, fit.object_class) ||
          !may_join(b, fit.object_class))
        continue;
      candidates[i] = Candidate{std::move(joined), std::move(m), fit};
      candidates.erase(candidates.begin() + std::ptrdiff_t(j));
      j = i;  // the joined part may take a third piece
    }
  }
}

// A banana-coloured piece shorter than a typical banana, one of whose ends a nearer object hides
// (the rest of the banana lies behind an apple), is fitted as a banana that continues there:
// its middle half a typical banana from its free end, not the middle of what is seen. Were the
// banana all in view, that is off by half its length's difference from a typical one at most;
// a piece too short to pass for a whole banana becomes one.
void TabletopDetector::complete_hidden_bananas(std::vector<Candidate>& candidates,
                                               const RgbdFrame& frame,
                                               const TabletopSegmentation& segmentation) const {
  const PlaneFrame plane(segmentation.plane);
  const DepthGeometry& geometry = segmenter_.geometry();
  const double unit = geometry.calibration().depth_unit_m;
  constexpr double kMinVisibleShare = 0.2;
  const double typical_chord = typical_banana_chord_m(options_.models);
  for (Candidate& c : candidates) {
    if (!banana_coloured(c.measure)) continue;
    const bool detected = c.fit.confidence() >= options_.min_confidence;
    if (detected && (c.fit.object_class != ObjectClass::banana || c.fit.size_m >= typical_chord))
      continue;
    const std::optional<cv::Point> end =
        detail::hidden_end(c.part, frame.depth, segmentation.height, unit);
    if (!end) continue;
    // Where the part ends behind the occluder: its own median depth is close enough to place
    // the cut's side along the banana's axis.
    const Eigen::Index i = Eigen::Index(end->y) * geometry.width() + end->x;
    const double z = c.measure.median_depth_m;
    const Eigen::Vector3d point(geometry.ray_x()[i] * z, geometry.ray_y()[i] * z, z);
    const Eigen::Vector2d foot((point - plane.origin).dot(plane.e1),
                               (point - plane.origin).dot(plane.e2));
    const ModelFit fit = fit_banana(c.measure, plane, options_.models, &foot, kMinVisibleShare);
    if (fit.confidence() >= options_.min_confidence) c.fit = fit;
  }
}

// Basket walls: tall non-fruit parts within a basket's diameter of the largest one, fitted
// together. Returns which of `walls` (sorted here, largest first) became part of a basket.
std::vector<bool> TabletopDetector::add_baskets(std::vector<const Candidate*>& walls,
                                                const SupportPlane& support,
                                                std::vector<Detection>& detections) const {
  std::sort(walls.begin(), walls.end(), [](const Candidate* a, const Candidate* b) {
    return a->part.pixels > b->part.pixels;
  });
  const PlaneFrame plane(support);
  std::vector<bool> grouped(walls.size(), false), in_basket(walls.size(), false);
  for (std::size_t i = 0; i < walls.size(); ++i) {
    if (grouped[i]) continue;
    std::vector<std::size_t> members{i};
    std::vector<const PartMeasure*> group{&walls[i]->measure};
    cv::Rect box = walls[i]->part.box;
    const Eigen::Vector3d seed = walls[i]->measure.points[walls[i]->measure.points.size() / 2];
    for (std::size_t j = i + 1; j < walls.size(); ++j) {
      const auto& points = walls[j]->measure.points;
      if (grouped[j] ||
          (points[points.size() / 2] - seed).norm() > 2.0 * options_.models.basket_radius_max_m)
        continue;
      members.push_back(j);
      group.push_back(&walls[j]->measure);
      box |= walls[j]->part.box;
      grouped[j] = true;
    }
    const std::optional<ModelFit> basket = fit_basket(group, plane, options_.models);
    if (!basket || basket->confidence() < options_.min_confidence) continue;
    cv::Mat mask = cv::Mat::zeros(box.size(), CV_8UC1);
    for (std::size_t j : members) {
      in_basket[j] = true;
      const TabletopPart& part = walls[j]->part;
      mask(cv::Rect(part.box.tl() - box.tl(), part.box.size())) |= part.mask;
    }
    detections.push_back(make_detection(*basket, box, mask));
  }
  return in_basket;
}

TabletopAnalysis TabletopDetector::analyse(const RgbdFrame& frame) const {
  TabletopAnalysis analysis;
  const bool depth_ok = !frame.depth.empty() && frame.depth.type() == CV_16UC1 &&
                        frame.depth.cols == segmenter_.geometry().width() &&
                        frame.depth.rows == segmenter_.geometry().height();
  if (depth_ok) analysis.segmentation = segmenter_.segment(frame);
  if (!depth_ok || !analysis.segmentation.plane.found) {
    analysis.detections = colour_.detect(frame);
    return analysis;
  }
  analysis.used_depth = true;
  const cv::Mat& classes = analysis.segmentation.colour_classes;
  std::vector<Candidate> candidates = fit_parts(frame, analysis.segmentation, classes);
  join_pieces_behind(candidates, frame, analysis.segmentation, classes);
  complete_hidden_bananas(candidates, frame, analysis.segmentation);
  merge_oversplit(candidates, frame, analysis.segmentation, classes);
  std::vector<const Candidate*> walls, others;
  for (const Candidate& c : candidates) {
    if (c.fit.confidence() >= options_.min_confidence) {
      analysis.detections.push_back(make_detection(c.fit, c.part.box, c.part.mask));
    } else if (c.measure.top_m >= 0.04 && c.measure.length_m >= 0.08) {
      walls.push_back(&c);
    } else {
      others.push_back(&c);
    }
  }
  const std::vector<bool> in_basket =
      add_baskets(walls, analysis.segmentation.plane, analysis.detections);
  std::stable_sort(analysis.detections.begin(), analysis.detections.end(),
                   [](const Detection& a, const Detection& b) { return a.confidence > b.confidence; });
  for (std::size_t i = 0; i < walls.size(); ++i) {
    if (!in_basket[i]) others.push_back(walls[i]);
  }
  analysis.rejected = rejected_objects(others);
  return analysis;
}

std::vector<RejectedObject> TabletopDetector::rejected_objects(
    const std::vector<const Candidate*>& parts) {
  std::vector<RejectedObject> rejected;
  for (const Candidate* c : parts) {
    RejectedObject r;
    r.box = c->part.box;
    r.pixels = c->part.pixels;
    r.centre_camera = median_point(c->measure.points);
    r.top_m = c->measure.top_m;
    r.length_m = c->measure.length_m;
    r.width_m = c->measure.width_m;
    r.best_class = c->fit.object_class;
    r.best_confidence = c->fit.confidence();
    rejected.push_back(r);
  }
  std::stable_sort(
      rejected.begin(), rejected.end(),
      [](const RejectedObject& a, const RejectedObject& b) { return a.pixels > b.pixels; });
  return rejected;
}

std::vector<Detection> TabletopDetector::detect(const RgbdFrame& frame) const {
  return analyse(frame).detections;
}

std::vector<Detection> TabletopDetector::gate_boxes(const std::vector<Detection>& boxes,
                                                    const TabletopAnalysis& analysis) const {
  if (!analysis.used_depth) return boxes;
  std::vector<Detection> kept;
  for (const Detection& box : boxes) {
    const Detection* best = nullptr;
    double best_fill = options_.min_box_fill;
    for (const Detection& object : analysis.detections) {
      if (object.object_class != box.object_class) continue;
      const cv::Rect common = object.box & box.box;
      if (common.area() == 0) continue;
      const int inside = cv::countNonZero(object.mask(cv::Rect(common.tl() - object.box.tl(), common.size())));
      const double fill = double(inside) / double(std::max(1, box.box.area()));
      if (fill >= best_fill && inside * 2 >= object.mask_pixels()) {
        best_fill = fill;
        best = &object;
      }
    }
    if (best == nullptr) continue;
    Detection gated = *best;
    gated.label = box.label;
    gated.confidence = std::min(box.confidence, best->confidence);
    kept.push_back(std::move(gated));
  }
  return kept;
}

}  // namespace lookahead::robot::perception
