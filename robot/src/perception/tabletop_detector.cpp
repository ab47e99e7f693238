// Detections from the tabletop segmentation and the shape models.
#include "lookahead/robot/perception/tabletop_detector.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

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

struct SizeSplit {
  int count = 1;
  bool along_major = true;  // false: side by side, split across the long axis
};

// The ways a part may hold several fruit of its colour: longer than one (end to end), wider
// than one (side by side), larger than one apple.
std::vector<SizeSplit> size_splits(const PartMeasure& m, const ShapeModelOptions& options) {
  std::vector<SizeSplit> splits;
  const double yellow = m.colours[3], apple = m.colours[1] + m.colours[2];
  if (yellow >= apple) {
    const double one = options.banana_length_max_m + options.banana_thickness_max_m;
    if (m.length_m > one) splits.push_back({std::max(2, int(std::lround(m.length_m / (0.8 * one)))), true});
    // One curved banana is its thickness plus its bend's sagitta wide.
    const double wide = 2.0 * options.banana_thickness_max_m - 0.015;
    if (m.width_m > wide) splits.push_back({std::max(2, int(std::lround(m.width_m / (0.5 * wide)))), false});
    return splits;
  }
  const double one = 2.0 * options.apple_radius_max_m;
  if (m.length_m > 1.5 * one) splits.push_back({int(std::lround(m.length_m / (1.1 * one))), true});
  return splits;
}

// k-segments clustering: each piece is a straight segment (centroid, principal direction,
// extent); pixels go to the nearest segment. Fruit lying crossed or at different angles are
// separated along their own axes rather than at the middle of the blob.
void refine_as_segments(const std::vector<cv::Point>& pixels, int k, cv::Mat& labels) {
  struct Segment {
    Eigen::Vector2d centre = Eigen::Vector2d::Zero(), direction = Eigen::Vector2d::UnitX();
    double low = 0, high = 0;
  };
  std::vector<Segment> segments(static_cast<std::size_t>(k));
  for (int iteration = 0; iteration < 8; ++iteration) {
    for (int j = 0; j < k; ++j) {
      Segment& s = segments[std::size_t(j)];
      Eigen::Vector2d sum = Eigen::Vector2d::Zero();
      int n = 0;
      for (std::size_t i = 0; i < pixels.size(); ++i) {
        if (labels.at<int>(int(i)) == j) {
          sum += Eigen::Vector2d(pixels[i].x, pixels[i].y);
          ++n;
        }
      }
      if (n < 3) return;
      s.centre = sum / n;
      Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
      s.low = s.high = 0;
      for (std::size_t i = 0; i < pixels.size(); ++i) {
        if (labels.at<int>(int(i)) != j) continue;
        const Eigen::Vector2d d = Eigen::Vector2d(pixels[i].x, pixels[i].y) - s.centre;
        scatter += d * d.transpose();
      }
      s.direction = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(scatter).eigenvectors().col(1);
      for (std::size_t i = 0; i < pixels.size(); ++i) {
        if (labels.at<int>(int(i)) != j) continue;
        const double t = (Eigen::Vector2d(pixels[i].x, pixels[i].y) - s.centre).dot(s.direction);
        s.low = std::min(s.low, t);
        s.high = std::max(s.high, t);
      }
    }
    for (std::size_t i = 0; i < pixels.size(); ++i) {
      const Eigen::Vector2d p(pixels[i].x, pixels[i].y);
      double best = 1e18;
      for (int j = 0; j < k; ++j) {
        const Segment& s = segments[std::size_t(j)];
        const double t = std::clamp((p - s.centre).dot(s.direction), s.low, s.high);
        const double d = (p - s.centre - t * s.direction).squaredNorm();
        if (d < best) {
          best = d;
          labels.at<int>(int(i)) = j;
        }
      }
    }
  }
}

// One blob cut into k pieces: k-means on the pixels' coordinate along (or across) the blob's
// principal axis in the image.
std::vector<TabletopPart> split_part(const TabletopPart& part, SizeSplit split) {
  std::vector<cv::Point> pixels;
  cv::findNonZero(part.mask, pixels);
  if (int(pixels.size()) < 2 * split.count) return {part};
  const cv::Moments moments = cv::moments(part.mask, true);
  const double angle = 0.5 * std::atan2(2.0 * moments.mu11, moments.mu20 - moments.mu02);
  const double ax = split.along_major ? std::cos(angle) : -std::sin(angle);
  const double ay = split.along_major ? std::sin(angle) : std::cos(angle);
  std::vector<float> coordinate(pixels.size());
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    coordinate[i] = float(ax * pixels[i].x + ay * pixels[i].y);
  }
  cv::Mat labels(detail::kmeans_1d(coordinate, split.count), true);
  refine_as_segments(pixels, split.count, labels);
  std::vector<TabletopPart> pieces;
  for (int j = 0; j < split.count; ++j) {
    cv::Mat mask = cv::Mat::zeros(part.mask.size(), CV_8UC1);
    int count = 0;
    for (std::size_t i = 0; i < pixels.size(); ++i) {
      if (labels.at<int>(int(i)) != j) continue;
      mask.at<std::uint8_t>(pixels[i]) = 255;
      ++count;
    }
    if (count == 0) continue;
    const cv::Rect inner = cv::boundingRect(mask);
    pieces.push_back(TabletopPart{inner + part.box.tl(), mask(inner).clone(), count});
  }
  return pieces;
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

std::vector<TabletopDetector::Candidate> TabletopDetector::fit_parts(
    const RgbdFrame& frame, const TabletopSegmentation& segmentation, const cv::Mat& colour_classes) const {
  const PlaneFrame plane(segmentation.plane);
  const DepthGeometry& geometry = segmenter_.geometry();
  std::vector<Candidate> candidates;
  for (const TabletopPart& part : segmentation.parts) {
    PartMeasure measure = measure_part(part, frame.depth, segmentation.height, colour_classes, geometry,
                                       plane, options_.models);
    const ModelFit fit = best_fit(measure, plane, options_.models);
    // A split is kept when its pieces fit their models better than the whole did.
    std::vector<Candidate> best;
    double best_score = fit.confidence();
    for (const SizeSplit& split : size_splits(measure, options_.models)) {
      if (split.count > 4) continue;
      std::vector<Candidate> pieces;
      double sum = 0;
      for (TabletopPart& piece : split_part(part, split)) {
        PartMeasure m = measure_part(piece, frame.depth, segmentation.height, colour_classes, geometry,
                                     plane, options_.models);
        const ModelFit f = best_fit(m, plane, options_.models);
        pieces.push_back(Candidate{std::move(piece), std::move(m), f});
      }
      // Bananas cut end to end: the middle of each is measured from its free end.
      for (std::size_t i = 0; split.along_major && i < pieces.size(); ++i) {
        if (pieces[i].fit.object_class != ObjectClass::banana) continue;
        const Eigen::Vector2d own = mean_foot(pieces[i].measure);
        const Eigen::Vector2d* nearest = nullptr;
        Eigen::Vector2d cut;
        for (std::size_t j = 0; j < pieces.size(); ++j) {
          const Eigen::Vector2d other = mean_foot(pieces[j].measure);
          if (j == i || (nearest != nullptr && (other - own).norm() >= (cut - own).norm() * 2.0)) continue;
          cut = 0.5 * (own + other);
          nearest = &cut;
        }
        if (nearest != nullptr) pieces[i].fit = fit_banana(pieces[i].measure, plane, options_.models, nearest);
      }
      for (const Candidate& piece : pieces) sum += piece.fit.confidence();
      if (pieces.size() >= 2 && sum / double(pieces.size()) > best_score) {
        best_score = sum / double(pieces.size());
        best = std::move(pieces);
      }
    }
    if (!best.empty()) {
      for (Candidate& piece : best) candidates.push_back(std::move(piece));
      continue;
    }
    candidates.push_back(Candidate{part, std::move(measure), fit});
  }
  return candidates;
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
  const bool have_colour = !frame.colour.empty() && frame.colour.size() == frame.depth.size();
  // Colour classes only where there are parts (the rest of the frame is table).
  cv::Mat classes;
  if (have_colour) {
    cv::Rect region;
    for (const TabletopPart& part : analysis.segmentation.parts) region |= part.box;
    classes = cv::Mat::zeros(frame.colour.size(), CV_8UC1);
    if (region.area() > 0) fruit_colour_classes(frame.colour(region)).copyTo(classes(region));
  }
  std::vector<Candidate> candidates = fit_parts(frame, analysis.segmentation, classes);
  std::vector<const Candidate*> walls;
  for (const Candidate& c : candidates) {
    if (c.fit.confidence() >= options_.min_confidence) {
      analysis.detections.push_back(make_detection(c.fit, c.part.box, c.part.mask));
    } else if (c.measure.top_m >= 0.04 && c.measure.length_m >= 0.08) {
      walls.push_back(&c);
    }
  }
  // Basket walls: tall non-fruit parts within a basket's diameter of the largest one.
  std::sort(walls.begin(), walls.end(), [](const Candidate* a, const Candidate* b) {
    return a->part.pixels > b->part.pixels;
  });
  const PlaneFrame plane(analysis.segmentation.plane);
  std::vector<bool> used(walls.size(), false);
  for (std::size_t i = 0; i < walls.size(); ++i) {
    if (used[i]) continue;
    std::vector<const PartMeasure*> group{&walls[i]->measure};
    cv::Rect box = walls[i]->part.box;
    const Eigen::Vector3d seed = walls[i]->measure.points[walls[i]->measure.points.size() / 2];
    for (std::size_t j = i + 1; j < walls.size(); ++j) {
      const auto& points = walls[j]->measure.points;
      if (used[j] || (points[points.size() / 2] - seed).norm() > 2.0 * options_.models.basket_radius_max_m)
        continue;
      group.push_back(&walls[j]->measure);
      box |= walls[j]->part.box;
      used[j] = true;
    }
    const std::optional<ModelFit> basket = fit_basket(group, plane, options_.models);
    if (!basket || basket->confidence() < options_.min_confidence) continue;
    cv::Mat mask = cv::Mat::zeros(box.size(), CV_8UC1);
    for (std::size_t j = i; j < walls.size(); ++j) {
      if (j != i && !used[j]) continue;
      const TabletopPart& part = walls[j]->part;
      if ((part.box & box) == part.box) mask(cv::Rect(part.box.tl() - box.tl(), part.box.size())) |= part.mask;
    }
    analysis.detections.push_back(make_detection(*basket, box, mask));
  }
  std::stable_sort(analysis.detections.begin(), analysis.detections.end(),
                   [](const Detection& a, const Detection& b) { return a.confidence > b.confidence; });
  return analysis;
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
