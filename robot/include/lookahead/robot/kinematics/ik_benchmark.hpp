#pragma once
// The IK benchmark protocol of TRAC-IK (Beeson and Ames, 2015), as a library function so that
// `robot ik-bench`, the tests and the micro-benchmarks share it:
//   - draw `samples` joint vectors uniformly inside the limits (continuous: [-pi, pi)) from
//     std::mt19937(sample_seed), and take their forward kinematics as targets (reachable);
//   - solve each from the middle of the limits with the given IkOptions (default: tolerances
//     1e-5, 5 ms budget);
//   - report the solve rate and the mean / median wall time per solve, failures included.
// In position_and_axis mode the target axis direction is the sampled pose's tool axis.
// A solve only counts when the solver says solved AND an independent forward kinematics check
// of the returned joints meets the tolerances inside the limits.
//
// Exceptions: std::invalid_argument when the sample count is not positive.
#include <cstdint>
#include <vector>

#include "lookahead/robot/kinematics/chain_model.hpp"
#include "lookahead/robot/kinematics/ik_solver.hpp"

namespace lookahead::robot::kinematics {

struct IkBenchmarkOptions {
  int samples = 10000;
  std::uint32_t sample_seed = 2015;
  IkOptions ik;  // the solver's options for every sample (random_seed is varied per sample)
};

struct IkBenchmarkReport {
  int samples = 0;
  int solved = 0;
  double solve_rate_percent = 0.0;
  double mean_ms = 0.0;
  double median_ms = 0.0;
  double max_ms = 0.0;
  double mean_iterations = 0.0;
  // Process CPU time of the whole run divided by the samples (targets included): on a loaded
  // machine the wall-clock figures include preemption, this one does not.
  double cpu_mean_ms = 0.0;
  double worst_position_error = 0.0;     // m, over solved samples
  double worst_orientation_error = 0.0;  // rad, over solved samples
};

IkBenchmarkReport run_ik_benchmark(const ChainModel& model, const IkBenchmarkOptions& options);

}  // namespace lookahead::robot::kinematics
