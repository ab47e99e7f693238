#pragma once
// What the world offers the executor: observations of objects with positions, and skills that
// act on them. Both are abstract so that the same loop runs against a pure-C++ fake world, the
// simulated table (renderer + detector + arm driver on the Dynamixel simulator) or a person
// acting by hand (manual mode).
//
// Exceptions: observe() throws WorldError.

#include <string>
#include <vector>

namespace lookahead::executor {

// A point in the robot base frame, metres (z up, table surface at z = 0).
struct Point3 {
  double x = 0.0, y = 0.0, z = 0.0;
  bool operator==(const Point3&) const = default;
};
double distance(const Point3& a, const Point3& b);
double planar_distance(const Point3& a, const Point3& b);  // in the table plane (x, y)
// "(x, y, z)" in millimetre precision, for messages.
std::string format_point(const Point3& p);

// One object as perception reports it.
struct ObservedObject {
  std::string object_class;  // "apple", "banana", "basket"
  double confidence = 1.0;
  Point3 position;  // centre, robot frame
  int pixels = 0;   // depth pixels used by the localiser (0 for non-camera sources)
  Point3 axis;      // unit long axis (a banana's) in the robot frame; zero when round
};

struct Observation {
  std::vector<ObservedObject> objects;
  double detection_seconds = 0.0;     // time spent detecting (0 when the source has none)
  double localisation_seconds = 0.0;  // time spent turning detections into 3-D positions
  std::string source;                 // "fake", "simulation frame 12", "frames/0003.png"
};

class ObservationSource {
 public:
  virtual ~ObservationSource() = default;
  // Looks at the scene now. Throws WorldError when no observation can be made.
  virtual Observation observe() = 0;
};

}  // namespace lookahead::executor
