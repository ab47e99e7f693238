#pragma once
// Per-class 3D shape models of the objects on the table, fitted to the points of one
// segmented part (tabletop_segmenter.hpp), and the class decision from shape and colour.
//
//  apple   a sphere of radius 3-5 cm resting on the plane: its centre (in the plane) and
//          radius are fitted by Gauss-Newton to the visible surface, the centre's height
//          being its radius;
//  banana  a lying tube 3.5-4.5 cm thick whose centre line is 15-22 cm long: the thickness
//          is the part's top height; each surface point is moved back onto the centre line
//          (away from the camera, across the long axis) and the centre is the middle of the
//          centre line, gripped across its axis; its footprint is at least half its thickness
//          wide (a lying tube, not an upright surface such as a wall's foot);
//  basket  an open cylinder: a circle fitted to the footprint of its wall (its front and the
//          inside of its far wall are separate parts: the rim hides the bottom between them).
// Each score is 1 inside the model's ranges and falls off linearly outside them; the fit
// residual scales the sphere's score. Confidence = shape score x colour score (the share of
// the part's pixels in the class' colours, full at 60 %), so a blob of the wrong size or the
// wrong colour is never confidently fruit.
//
// Exceptions: none but std::bad_alloc: a fit that cannot be made gives a zero confidence.

#include <Eigen/Core>
#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "lookahead/robot/perception/detection.hpp"
#include "lookahead/robot/perception/fruit_colours.hpp"
#include "lookahead/robot/perception/registration.hpp"
#include "lookahead/robot/perception/support_plane.hpp"
#include "lookahead/robot/perception/tabletop_segmenter.hpp"

namespace lookahead::robot::perception {

struct ShapeModelOptions {
  double apple_radius_min_m = 0.03, apple_radius_max_m = 0.05;
  double banana_length_min_m = 0.15, banana_length_max_m = 0.22;  // centre line
  double banana_bend_radius_m = 0.15;  // a typical banana's centre-line curvature radius
  double banana_thickness_min_m = 0.035, banana_thickness_max_m = 0.045;
  double basket_radius_min_m = 0.07, basket_radius_max_m = 0.20;
  double tolerance = 0.3;      // relative distance outside a range at which a score is 0
  double full_colour_share = 0.6;
  int max_fit_points = 600;    // points used by the fits (an even subsample)
};

// The points of one part and what is measured on them, in the plane's coordinates: q = the
// foot of a point on the plane (2D, origin under the camera), h = its height.
struct PartMeasure {
  std::vector<Eigen::Vector3d> points;  // camera frame
  std::vector<Eigen::Vector2d> foot;
  std::vector<double> height;
  double top_m = 0;                     // 95th percentile of the height
  Eigen::Vector2d major_axis = Eigen::Vector2d::UnitX();
  double length_m = 0, width_m = 0;     // footprint extents along / across the major axis
  double median_depth_m = 0;
  std::array<double, kFruitColours> colours{};
};

struct PlaneFrame {
  Eigen::Vector3d origin, e1, e2, normal;  // origin: the foot of the camera on the plane
  explicit PlaneFrame(const SupportPlane& plane);
  Eigen::Vector3d point(const Eigen::Vector2d& foot, double height) const {
    return origin + foot.x() * e1 + foot.y() * e2 + height * normal;
  }
};

struct ModelFit {
  ObjectClass object_class = ObjectClass::apple;
  double shape_score = 0, colour_score = 0;
  double confidence() const { return shape_score * colour_score; }
  Eigen::Vector3d centre_camera = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis_camera = Eigen::Vector3d::Zero();
  double size_m = 0;  // apple radius, banana centre-line length, basket radius
};

PartMeasure measure_part(const TabletopPart& part, const cv::Mat& depth, const cv::Mat& height,
                         const cv::Mat& colour_classes, const DepthGeometry& geometry,
                         const PlaneFrame& frame, const ShapeModelOptions& options);

ModelFit fit_apple(const PartMeasure& measure, const PlaneFrame& frame, const ShapeModelOptions& options);
// The chord of a banana of the middle length and the typical bend (its extent without the tips).
double typical_banana_chord_m(const ShapeModelOptions& options);

// `cut_at` (plane coordinates): for a piece cut from a longer blob, a point of the cut. Its far
// end is then the banana's only true end, and the middle is half a typical banana from it.
// A visible piece must be at least `min_visible_share` of the shortest banana long.
ModelFit fit_banana(const PartMeasure& measure, const PlaneFrame& frame,
                    const ShapeModelOptions& options, const Eigen::Vector2d* cut_at = nullptr,
                    double min_visible_share = 0.4);
// A basket from the parts of its wall (one or several measures), if they fit a circle.
std::optional<ModelFit> fit_basket(const std::vector<const PartMeasure*>& walls, const PlaneFrame& frame,
                                   const ShapeModelOptions& options);

// 1 inside [low, high], falling linearly to 0 at `tolerance` (relative) outside.
double range_score(double value, double low, double high, double tolerance);

}  // namespace lookahead::robot::perception
