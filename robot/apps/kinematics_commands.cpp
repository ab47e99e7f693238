// `robot fk`, `robot ik`, `robot ik-bench`: thin command-line front ends of the kinematics
// library. Exit codes are Fast Downward's where the meaning exists (the table is in
// robot_main.cpp and the README): 0 ok, 2 bad command line, 12 IK did not reach the target
// (best effort: an incomplete search that ended without a solution), 31 URDF/model errors.
#include <boost/program_options.hpp>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "command_registry.hpp"
#include "lookahead/robot/kinematics/chain_model.hpp"
#include "lookahead/robot/kinematics/forward_kinematics.hpp"
#include "lookahead/robot/kinematics/ik_benchmark.hpp"
#include "lookahead/robot/kinematics/ik_solver.hpp"
#include "lookahead/support/option_values.hpp"
#include "usage_error.hpp"

namespace po = boost::program_options;
namespace kin = lookahead::robot::kinematics;

namespace {

using lookahead::robot::app::kExitUsage;
using lookahead::robot::app::UsageError;
constexpr int kExitNotSolved = 12;
constexpr int kExitModel = 31;

std::vector<double> parse_list(const std::string& text, const std::string& what) {
  std::vector<double> values;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    try {
      // Finite only: a NaN joint or target would flow through as a NaN pose.
      values.push_back(lookahead::support::parse_finite(item, what));
    } catch (const lookahead::support::OptionValueError& error) {
      throw UsageError(error.what());
    }
  }
  return values;
}

Eigen::VectorXd to_vector(const std::vector<double>& values) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(values.size()));
  for (std::size_t i = 0; i < values.size(); ++i) v[static_cast<Eigen::Index>(i)] = values[i];
  return v;
}

Eigen::Vector3d parse_vector3(const std::string& text, const std::string& what) {
  const std::vector<double> v = parse_list(text, what);
  if (v.size() != 3) throw UsageError(what + " needs three comma-separated values");
  return {v[0], v[1], v[2]};
}

std::string format_vector(const Eigen::VectorXd& v, int precision = 6) {
  std::ostringstream out;
  out << std::setprecision(precision) << std::fixed;
  for (Eigen::Index i = 0; i < v.size(); ++i) out << (i ? "," : "") << v[i];
  return out.str();
}

Eigen::Vector3d rpy_of(const Eigen::Matrix3d& r) {
  // URDF convention: R = Rz(yaw) Ry(pitch) Rx(roll).
  const double pitch = std::atan2(-r(2, 0), std::hypot(r(0, 0), r(1, 0)));
  const double roll = std::atan2(r(2, 1), r(2, 2));
  const double yaw = std::atan2(r(1, 0), r(0, 0));
  return {roll, pitch, yaw};
}

Eigen::Matrix3d rotation_of_rpy(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

// Common parsing: positional URDF plus --base and --tip; returns false after printing help.
struct ChainArgs {
  std::string urdf;
  std::string base;
  std::string tip;
};

void add_chain_options(po::options_description& options, ChainArgs& chain) {
  options.add_options()("help,h", "print this help")("urdf", po::value<std::string>(&chain.urdf),
                                                     "URDF file (positional)")(
      "base", po::value<std::string>(&chain.base)->required(), "base link of the chain")(
      "tip", po::value<std::string>(&chain.tip)->required(), "tip link of the chain");
}

bool parse(const std::vector<std::string>& args, const po::options_description& options,
           const std::string& usage, po::variables_map& vm) {
  po::positional_options_description positional;
  positional.add("urdf", 1);
  try {
    po::store(po::command_line_parser(args).options(options).positional(positional).run(), vm);
    if (vm.count("help")) {
      std::cout << usage << "\n" << options << "\n";
      return false;
    }
    if (!vm.count("urdf")) throw UsageError("missing URDF file");
    po::notify(vm);
  } catch (const po::error& error) {
    throw UsageError(error.what());
  }
  return true;
}

template <typename Body>
int guarded(const std::string& command, Body body) {
  try {
    return body();
  } catch (const UsageError& error) {
    std::cerr << "robot " << command << ": " << error.what() << " (see --help)\n";
    return kExitUsage;
  } catch (const kin::ModelError& error) {
    std::cerr << "robot " << command << ": " << error.what() << "\n";
    return kExitModel;
  }
}

int run_fk(const std::vector<std::string>& args) {
  return guarded("fk", [&] {
    ChainArgs chain;
    std::string joints_text;
    po::options_description options("robot fk options");
    add_chain_options(options, chain);
    options.add_options()("joints", po::value<std::string>(&joints_text)->required(),
                          "joint values q1,q2,... (rad or m)");
    po::variables_map vm;
    if (!parse(args, options,
               "usage: robot fk URDF --base LINK --tip LINK --joints q1,q2,...\n"
               "Prints the tip pose in the base frame.",
               vm)) {
      return 0;
    }
    const kin::ChainModel model = kin::load_chain_from_file(chain.urdf, chain.base, chain.tip);
    const Eigen::VectorXd q = to_vector(parse_list(joints_text, "--joints"));
    if (q.size() != model.joint_count()) {
      throw UsageError("--joints has " + std::to_string(q.size()) + " values, the chain has " +
                       std::to_string(model.joint_count()) + " joints");
    }
    const Eigen::Isometry3d tip = kin::forward_kinematics(model, q);
    const Eigen::Quaterniond quaternion(tip.linear());
    std::cout << std::setprecision(6) << std::fixed;
    std::cout << "position (m): " << format_vector(tip.translation()) << "\n";
    std::cout << "rpy (rad): " << format_vector(rpy_of(tip.linear())) << "\n";
    std::cout << "quaternion (x,y,z,w): "
              << format_vector(Eigen::Vector4d(quaternion.x(), quaternion.y(), quaternion.z(),
                                               quaternion.w()))
              << "\n";
    std::cout << "matrix:\n" << tip.matrix() << "\n";
    if (!model.within_limits(q)) std::cout << "warning: joints outside the limits\n";
    return 0;
  });
}

kin::IkSolverKind parse_solver(const std::string& name) {
  if (name == "dls") return kin::IkSolverKind::dls;
  if (name == "nlopt") return kin::IkSolverKind::nlopt;
  if (name == "combined") return kin::IkSolverKind::combined;
  throw UsageError("--solver must be dls, nlopt or combined, not '" + name + "'");
}

void add_ik_options(po::options_description& options, double& budget_ms, double& tolerance,
                    std::string& solver, std::string& tool_axis, unsigned& random_seed) {
  options.add_options()("budget-ms", po::value<double>(&budget_ms)->default_value(5.0),
                        "time budget per solve (ms)")(
      "tolerance", po::value<double>(&tolerance)->default_value(1e-5),
      "position (m) and orientation (rad) tolerance")(
      "solver", po::value<std::string>(&solver)->default_value("combined"),
      "dls, nlopt or combined")("tool-axis",
                                po::value<std::string>(&tool_axis)->default_value("0,0,1"),
                                "tool axis in the tip frame for the axis goal")(
      "random-seed", po::value<unsigned>(&random_seed)->default_value(42),
      "seed of the random restarts");
}

// Boost reads "nan" and "inf" as doubles; the solvers need a finite, positive budget.
void check_ik_numbers(double budget_ms, double tolerance) {
  if (!(std::isfinite(budget_ms) && budget_ms > 0 && budget_ms <= 3.6e6)) {
    throw UsageError("--budget-ms must be a positive number of milliseconds (at most an hour)");
  }
  if (!(std::isfinite(tolerance) && tolerance > 0)) {
    throw UsageError("--tolerance must be a positive number");
  }
}

int run_ik(const std::vector<std::string>& args) {
  return guarded("ik", [&] {
    ChainArgs chain;
    std::string target_text, axis_text, seed_text, solver, tool_axis;
    double budget_ms = 5.0, tolerance = 1e-5;
    unsigned random_seed = 42;
    po::options_description options("robot ik options");
    add_chain_options(options, chain);
    options.add_options()("target", po::value<std::string>(&target_text)->required(),
                          "x,y,z (m) for position only, or x,y,z,roll,pitch,yaw (rad) for a "
                          "full pose")(
        "axis", po::value<std::string>(&axis_text),
        "ax,ay,az: the tool axis must point along this base-frame direction")(
        "seed", po::value<std::string>(&seed_text), "seed q1,q2,... (default: middle of limits)")(
        "json", "print the result as JSON");
    add_ik_options(options, budget_ms, tolerance, solver, tool_axis, random_seed);
    po::variables_map vm;
    if (!parse(args, options,
               "usage: robot ik URDF --base LINK --tip LINK --target x,y,z[,roll,pitch,yaw]\n"
               "       [--axis ax,ay,az] [--seed q1,...] [--json]\n"
               "Solves inverse kinematics; exits 12 when the target was not reached.",
               vm)) {
      return 0;
    }
    const kin::ChainModel model = kin::load_chain_from_file(chain.urdf, chain.base, chain.tip);
    const std::vector<double> target_values = parse_list(target_text, "--target");
    if (target_values.size() != 3 && target_values.size() != 6) {
      throw UsageError("--target needs 3 (x,y,z) or 6 (x,y,z,roll,pitch,yaw) values");
    }
    check_ik_numbers(budget_ms, tolerance);
    kin::IkOptions ik;
    ik.time_budget = std::chrono::duration<double, std::milli>(budget_ms);
    ik.position_tolerance = tolerance;
    ik.orientation_tolerance = tolerance;
    ik.solver = parse_solver(solver);
    ik.random_seed = random_seed;
    Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
    target.translation() = Eigen::Vector3d(target_values[0], target_values[1], target_values[2]);
    if (vm.count("axis")) {
      if (target_values.size() == 6) throw UsageError("--axis goes with a 3-value --target");
      ik.mode = kin::IkGoalMode::position_and_axis;
      ik.axis_direction = parse_vector3(axis_text, "--axis");
      ik.tool_axis = parse_vector3(tool_axis, "--tool-axis");
    } else if (target_values.size() == 6) {
      ik.mode = kin::IkGoalMode::full_pose;
      target.linear() = rotation_of_rpy(target_values[3], target_values[4], target_values[5]);
    } else {
      ik.mode = kin::IkGoalMode::position_only;
    }
    const Eigen::VectorXd seed = vm.count("seed") ? to_vector(parse_list(seed_text, "--seed"))
                                                  : model.middle_configuration();
    kin::IkSolver ik_solver(model);
    const kin::IkResult result = ik_solver.solve(seed, target, ik);
    const double ms = std::chrono::duration<double, std::milli>(result.time).count();
    if (vm.count("json")) {
      std::cout << std::setprecision(9) << "{\"status\": \"" << kin::to_string(result.status)
                << "\", \"mode\": \"" << kin::to_string(ik.mode) << "\", \"joints\": ["
                << format_vector(result.joints, 9)
                << "], \"position_error\": " << result.position_error
                << ", \"orientation_error\": " << result.orientation_error
                << ", \"iterations\": " << result.iterations
                << ", \"attempts\": " << result.attempts << ", \"time_ms\": " << ms
                << ", \"message\": \"" << result.message << "\"}\n";
    } else {
      std::cout << "status: " << kin::to_string(result.status) << " (" << kin::to_string(ik.mode)
                << ")\n";
      if (!result.message.empty()) std::cout << "message: " << result.message << "\n";
      std::cout << "joints (rad): " << format_vector(result.joints) << "\n";
      std::cout << std::setprecision(3) << std::scientific
                << "position error: " << result.position_error << " m\n"
                << "orientation error: " << result.orientation_error << " rad\n"
                << std::defaultfloat << "iterations: " << result.iterations
                << ", attempts: " << result.attempts << ", time: " << ms << " ms\n";
    }
    if (result.status == kin::IkStatus::invalid_input) return kExitUsage;
    return result.status == kin::IkStatus::solved ? 0 : kExitNotSolved;
  });
}

int run_ik_bench(const std::vector<std::string>& args) {
  return guarded("ik-bench", [&] {
    ChainArgs chain;
    std::string solver, tool_axis, mode;
    double budget_ms = 5.0, tolerance = 1e-5;
    unsigned random_seed = 42, sample_seed = 2015;
    int samples = 10000;
    po::options_description options("robot ik-bench options");
    add_chain_options(options, chain);
    options.add_options()("samples", po::value<int>(&samples)->default_value(10000),
                          "number of random reachable poses")(
        "mode", po::value<std::string>(&mode)->default_value("pose"),
        "pose, position or axis (position plus --tool-axis direction)")(
        "sample-seed", po::value<unsigned>(&sample_seed)->default_value(2015),
        "seed of the sampled joint vectors");
    add_ik_options(options, budget_ms, tolerance, solver, tool_axis, random_seed);
    po::variables_map vm;
    if (!parse(args, options,
               "usage: robot ik-bench URDF --base LINK --tip LINK [--samples N] [--budget-ms T]\n"
               "TRAC-IK's protocol: FK of uniform random joints as targets, seed at the middle\n"
               "of the limits; the last line is `solve rate: R %, mean: M ms, median: D ms`.",
               vm)) {
      return 0;
    }
    const kin::ChainModel model = kin::load_chain_from_file(chain.urdf, chain.base, chain.tip);
    if (samples <= 0) throw UsageError("--samples must be > 0");
    check_ik_numbers(budget_ms, tolerance);
    kin::IkBenchmarkOptions bench;
    bench.samples = samples;
    bench.sample_seed = sample_seed;
    bench.ik.time_budget = std::chrono::duration<double, std::milli>(budget_ms);
    bench.ik.position_tolerance = tolerance;
    bench.ik.orientation_tolerance = tolerance;
    bench.ik.solver = parse_solver(solver);
    bench.ik.random_seed = random_seed;
    if (mode == "pose") {
      bench.ik.mode = kin::IkGoalMode::full_pose;
    } else if (mode == "position") {
      bench.ik.mode = kin::IkGoalMode::position_only;
    } else if (mode == "axis") {
      bench.ik.mode = kin::IkGoalMode::position_and_axis;
      bench.ik.tool_axis = parse_vector3(tool_axis, "--tool-axis");
    } else {
      throw UsageError("--mode must be pose, position or axis");
    }
    const kin::IkBenchmarkReport report = kin::run_ik_benchmark(model, bench);
    std::cout << "chain: " << chain.urdf << " " << chain.base << " -> " << chain.tip << " ("
              << model.joint_count() << " joints), mode: " << kin::to_string(bench.ik.mode)
              << ", solver: " << kin::to_string(bench.ik.solver) << ", budget: " << budget_ms
              << " ms, tolerance: " << tolerance << "\n";
    std::cout << "solved: " << report.solved << " / " << report.samples
              << ", max: " << std::setprecision(3) << std::fixed << report.max_ms
              << " ms, mean iterations: " << std::setprecision(1) << report.mean_iterations
              << std::scientific << std::setprecision(2)
              << ", worst solved errors: " << report.worst_position_error << " m, "
              << report.worst_orientation_error << " rad\n";
    std::cout << std::fixed << std::setprecision(4)
              << "cpu time per solve (process CPU / samples): " << report.cpu_mean_ms << " ms\n";
    std::cout << std::fixed << std::setprecision(2) << "solve rate: " << report.solve_rate_percent
              << " %, mean: " << std::setprecision(4) << report.mean_ms
              << " ms, median: " << report.median_ms << " ms\n";
    return 0;
  });
}

const lookahead::robot::app::CommandRegistrar fk_command{
    "fk", "forward kinematics: tip pose for joint values", &run_fk};
const lookahead::robot::app::CommandRegistrar ik_command{
    "ik", "inverse kinematics: joint values for a target pose", &run_ik};
const lookahead::robot::app::CommandRegistrar ik_bench_command{
    "ik-bench", "IK benchmark (TRAC-IK protocol): solve rate and time", &run_ik_bench};

}  // namespace
