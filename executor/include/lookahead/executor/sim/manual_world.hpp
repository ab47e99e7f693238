#pragma once
// Manual mode, as in the thesis' final test (Section 5.2.1: the arm was unavailable, so a
// person moved the fruit): each action is printed for a person to carry out by hand, and the
// scene is observed from camera frames, either colour/depth image pairs in a folder
// (`*_rgb.png` + `*_depth.png`, one pair per observation, in name order) or a Kinect through
// libfreenect where the build has it. Frames go through the colour detector and the localiser.
//
// Exceptions: WorldError, as each function says.

#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "lookahead/executor/core/observation.hpp"
#include "lookahead/executor/core/skills.hpp"

namespace lookahead::executor {

struct ManualWorldOptions {
  std::string frames_dir;       // empty: grab from the Kinect
  std::string camera_file;      // calibration JSON; empty: Kinect v1 registered defaults
  bool wait_for_person = true;  // wait for Enter after each printed action
};

class ManualWorld : public ObservationSource, public SkillExecutor {
 public:
  // Throws WorldError: no frames in the folder, no Kinect in this build, bad calibration.
  ManualWorld(ManualWorldOptions options, std::istream& in, std::ostream& out);
  ~ManualWorld() override;
  Observation observe() override;  // WorldError when the frames are used up
  SkillOutcome execute(const SkillCall& call) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lookahead::executor
