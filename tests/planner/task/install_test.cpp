// Installs the build tree to a temporary prefix, moves the prefix elsewhere (so that nothing
// can work through a path into the build tree or the first prefix), and checks what an
// installed Lookahead offers:
//  - the package's CMake files name imported targets, never library paths, the build tree or
//    the source tree;
//  - a planner-only consumer configures with OpenCV, Eigen3, urdfdom and NLopt hidden, and the
//    README's embedding example, compiled from README.md as written, plans and reports errors;
//  - an executor consumer links the whole stack through find_package;
//  - the installed executor runs the fruit task with LOOKAHEAD_DATA_DIR unset and, where a
//    mount namespace can be made, the source tree hidden;
//  - the installed Python package imports and solves.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace {

namespace fs = std::filesystem;

std::string quote(const fs::path& path) {
  std::string quoted;
  quoted += '\'';
  quoted += path.string();
  quoted += '\'';
  return quoted;
}

// Runs `command` through the shell with stdout and stderr into `log`; returns the exit code.
int run(std::string command, const fs::path& log) {
  command += " >";
  command += quote(log);
  command += " 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string read(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// The first ```cpp block after the "### Embedding" heading of README.md.
std::string embedding_example(const fs::path& readme) {
  const std::string text = read(readme);
  const std::size_t section = text.find("### Embedding\n");
  if (section == std::string::npos) return {};
  const std::string fence = "```cpp\n";
  const std::size_t begin = text.find(fence, section);
  if (begin == std::string::npos) return {};
  const std::size_t end = text.find("\n```", begin + fence.size());
  if (end == std::string::npos) return {};
  return text.substr(begin + fence.size(), end + 1 - begin - fence.size());
}

class Install : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    build_ = fs::path(LOOKAHEAD_BIN_DIR).parent_path();
    dir_ = fs::temp_directory_path() / ("lookahead-install-" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    const fs::path first = dir_ / "first-prefix";
    std::string install = "cmake --install ";
    install += quote(build_);
    install += " --prefix ";
    install += quote(first);
    install_status_ = run(install, dir_ / "install.log");
    if (install_status_ != 0) return;
    // Moved, not copied: the first prefix is gone, so nothing may refer to it.
    prefix_ = dir_ / "moved" / "prefix";
    fs::create_directories(prefix_.parent_path());
    fs::rename(first, prefix_);
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  void SetUp() override {
    ASSERT_EQ(install_status_, 0) << read(dir_ / "install.log");
  }

  // Configures and builds the consumer project for `component` with `extra` options.
  static void build_consumer(const std::string& component, const fs::path& binary,
                             const std::string& extra) {
    std::string configure = "cmake -S ";
    configure += quote(fs::path(LOOKAHEAD_SOURCE_DIR) / "tests/planner/task/consumer");
    configure += " -B ";
    configure += quote(binary);
    configure += " -DCMAKE_BUILD_TYPE=Release -DLOOKAHEAD_COMPONENT=";
    configure += component;
    configure += " -DCMAKE_PREFIX_PATH=";
    configure += quote(prefix_);
    configure += ' ';
    configure += extra;
    const fs::path log = binary.string() + ".log";
    ASSERT_EQ(run(configure, log), 0) << read(log);
    std::string compile = "cmake --build ";
    compile += quote(binary);
    ASSERT_EQ(run(compile, log), 0) << read(log);
  }

  static fs::path planner_consumer();
  // Whether this build makes the robot and executor libraries (so the prefix must hold them).
  static constexpr bool has_robot() { return LOOKAHEAD_TEST_HAVE_ROBOT; }

  static fs::path data(const std::string& relative) {
    return prefix_ / "share/lookahead" / relative;
  }

  static inline fs::path build_, dir_, prefix_;
  static inline int install_status_ = -1;
};

TEST_F(Install, PackageFilesNameTargetsNeverPaths) {
  const fs::path cmake_dir = prefix_ / "lib/cmake/Lookahead";
  std::vector<std::string> components{"Support", "Planner"};
  if (has_robot()) components.insert(components.end(), {"Robot", "Executor"});
  for (const auto& component : components) {
    EXPECT_TRUE(fs::exists(cmake_dir / ("Lookahead" + component + "Targets.cmake"))) << component;
  }
  for (const auto& entry : fs::directory_iterator(cmake_dir)) {
    const std::string text = read(entry.path());
    EXPECT_EQ(text.find(".so"), std::string::npos) << entry.path();
    EXPECT_EQ(text.find("/usr/lib"), std::string::npos) << entry.path();
    EXPECT_EQ(text.find(LOOKAHEAD_SOURCE_DIR), std::string::npos) << entry.path();
    EXPECT_EQ(text.find(build_.string()), std::string::npos) << entry.path();
  }
  if (has_robot()) {
    EXPECT_NE(read(cmake_dir / "LookaheadRobotTargets.cmake").find("urdfdom::urdfdom_model"),
              std::string::npos);
  }
}

// The planner-only consumer with the README's example, configured with the robot's
// dependencies hidden; built once per process (ctest runs each test in its own).
fs::path Install::planner_consumer() {
  const fs::path binary = dir_ / "planner-consumer";
  if (fs::exists(binary / "embedding_example")) return binary;
  const fs::path example = dir_ / "plan.cpp";
  const std::string code = embedding_example(fs::path(LOOKAHEAD_SOURCE_DIR) / "README.md");
  EXPECT_FALSE(code.empty()) << "no ```cpp block under ### Embedding in README.md";
  std::ofstream(example) << code;
  std::string hidden = "-DCMAKE_DISABLE_FIND_PACKAGE_OpenCV=ON -DCMAKE_DISABLE_FIND_PACKAGE_Eigen3=ON";
  hidden += " -DCMAKE_DISABLE_FIND_PACKAGE_urdfdom=ON -DCMAKE_DISABLE_FIND_PACKAGE_NLopt=ON";
  hidden += " -DEMBEDDING_EXAMPLE=";
  hidden += quote(example);
  build_consumer("planner", binary, hidden);
  return binary;
}

TEST_F(Install, PlannerOnlyConsumerNeedsNoRobotDependencies) {
  const fs::path binary = planner_consumer();
  ASSERT_TRUE(fs::exists(binary / "consumer"));
  const fs::path output = dir_ / "consumer.txt";
  std::string solve = quote(binary / "consumer");
  solve += ' ';
  solve += quote(data("pddl/boxes-doors/domain.pddl"));
  solve += ' ';
  solve += quote(data("pddl/boxes-doors/simple.pddl"));
  ASSERT_EQ(run(solve, output), 0) << read(output);
  // The optimal plan of the simple boxes-doors task has 11 steps (Fig. 5.3).
  EXPECT_NE(read(output).find("; cost = 11 (unit cost)\nvalid"), std::string::npos) << read(output);
}

TEST_F(Install, TheReadmeEmbeddingExamplePlansAndReportsErrors) {
  const fs::path program = planner_consumer() / "embedding_example";
  ASSERT_TRUE(fs::exists(program));
  const fs::path output = dir_ / "example.txt";
  auto plan = [&](const std::string& domain, const std::string& problem) {
    std::string command = quote(program);
    command += ' ';
    command += quote(domain);
    command += ' ';
    command += quote(problem);
    return run(command, output);
  };
  EXPECT_EQ(plan(data("pddl/fruits/domain.pddl"), data("pddl/fruits/problem.pddl")), 0);
  EXPECT_EQ(read(output), "(insert apple fruitbowl)\n; cost = 1 (unit cost)\n");
  EXPECT_EQ(plan(data("pddl/unsolvable/islands-domain.pddl"), data("pddl/unsolvable/islands.pddl")), 1);
  EXPECT_EQ(read(output), "no plan: unsolvable\n");
  const std::string missing = (dir_ / "missing.pddl").string();
  EXPECT_EQ(plan(data("pddl/fruits/domain.pddl"), missing), 3);
  EXPECT_EQ(read(output).rfind(missing + ": error: ", 0), 0u) << read(output);
  const fs::path broken = dir_ / "broken.pddl";
  std::ofstream(broken) << "(define (problem p)\n  (:domain fruits)\n  (:init (ontable))\n";
  EXPECT_EQ(plan(data("pddl/fruits/domain.pddl"), broken.string()), 3);
  EXPECT_EQ(read(output).rfind(broken.string() + ":", 0), 0u) << read(output);
  EXPECT_NE(read(output).find(": error: "), std::string::npos) << read(output);
}

#if LOOKAHEAD_TEST_HAVE_ROBOT
TEST_F(Install, ExecutorConsumerLinksTheWholeStack) {
  const fs::path binary = dir_ / "executor-consumer";
  build_consumer("executor", binary, "");
  const fs::path output = dir_ / "executor-consumer.txt";
  std::string command = quote(binary / "executor_consumer");
  command += ' ';
  command += quote(prefix_ / "share/lookahead");
  ASSERT_EQ(run(command, output), 0) << read(output);
  EXPECT_NE(read(output).find("result: goal reached"), std::string::npos) << read(output);
}

// True when this process may make a mount namespace (root, or user namespaces allowed).
bool can_hide_directories() {
  return std::system("unshare -m --propagation private true >/dev/null 2>&1") == 0;
}

// `command` with `hidden` covered by an empty tmpfs, in a private mount namespace.
std::string hiding(const fs::path& hidden, const std::string& command) {
  std::string inner = "mount -t tmpfs tmpfs ";
  inner += quote(hidden);
  inner += " && ";
  inner += command;
  std::string wrapped = "unshare -m --propagation private sh -c \"";
  wrapped += inner;
  wrapped += '"';
  return wrapped;
}

TEST_F(Install, InstalledExecutorRunsTheFruitTaskWithoutTheSourceTree) {
  const fs::path share = prefix_ / "share/lookahead";
  for (const char* file : {"executor/bindings/fruit-stacking.json", "pddl/fruit-stacking/domain.pddl",
                           "robot/urdf/thesis_arm.urdf", "robot/config/thesis_arm.json",
                           "robot/config/camera_kinect_v1.json"}) {
    EXPECT_TRUE(fs::is_regular_file(share / file)) << file;
  }
  for (const auto& entry : fs::recursive_directory_iterator(share)) {
    EXPECT_FALSE(entry.is_symlink()) << entry.path() << " links out of the prefix";
  }
  std::string executor = "cd ";
  executor += quote(dir_);
  executor += " && env -u LOOKAHEAD_DATA_DIR ";
  executor += quote(prefix_ / "bin/executor");
  executor += " run --scenario basic --quiet";
  const bool hide = can_hide_directories();
  if (!hide) std::cout << "no mount namespace here: the source tree stays visible\n";
  const fs::path output = dir_ / "executor.txt";
  ASSERT_EQ(run(hide ? hiding(LOOKAHEAD_SOURCE_DIR, executor) : executor, output), 0) << read(output);
  EXPECT_NE(read(output).find("result: goal reached"), std::string::npos) << read(output);

  // The variable overrides the place beside the program.
  std::string overridden = "LOOKAHEAD_DATA_DIR=";
  overridden += quote(dir_ / "nowhere");
  overridden += ' ';
  overridden += quote(prefix_ / "bin/executor");
  overridden += " run --scenario basic --world fake --quiet";
  EXPECT_EQ(run(overridden, output), 31) << read(output);
  EXPECT_NE(read(output).find((dir_ / "nowhere").string()), std::string::npos) << read(output);
}

#endif  // LOOKAHEAD_TEST_HAVE_ROBOT

#if LOOKAHEAD_TEST_HAVE_PYTHON
TEST_F(Install, InstalledPythonPackageSolves) {
  fs::path package;
  const fs::path lib = prefix_ / "lib";
  for (const auto& entry : fs::directory_iterator(lib)) {
    const fs::path candidate = entry.path() / "site-packages/lookahead";
    if (entry.path().filename().string().rfind("python", 0) == 0 && fs::exists(candidate)) {
      package = candidate;
    }
  }
  ASSERT_FALSE(package.empty()) << "no lookahead package under " << lib;
  const fs::path output = dir_ / "python.txt";
  std::string script = "import lookahead; r = lookahead.solve_files(";
  script += quote(data("pddl/boxes-doors/domain.pddl"));
  script += ", ";
  script += quote(data("pddl/boxes-doors/simple.pddl"));
  script += ", search='astar'); print(r.status, r.cost, lookahead.__file__)";
  std::string command = "cd ";
  command += quote(dir_);
  command += " && PYTHONPATH=";
  command += quote(package.parent_path());
  command += " python3 -c \"";
  command += script;
  command += '"';
  ASSERT_EQ(run(command, output), 0) << read(output);
  EXPECT_EQ(read(output).rfind("solved 11 " + (package / "__init__.py").string(), 0), 0u)
      << read(output);
}
#endif  // LOOKAHEAD_TEST_HAVE_PYTHON

}  // namespace
