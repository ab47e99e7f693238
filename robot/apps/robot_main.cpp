// The `robot` program: dispatches to the subcommands the components registered.
// Exit codes (kExitCodeTable below, printed by --help; the README has the same table).
#include <iostream>

#include "command_registry.hpp"
#include "lookahead/support/output_file.hpp"
#include "lookahead/support/version.hpp"
#include "usage_error.hpp"

namespace {

using lookahead::robot::app::kExitUsage;
constexpr int kExitError = 1;

const char* kExitCodeTable =
    "exit codes (Fast Downward's where the meaning exists; the kind is in the message):\n"
    "   0  ok\n"
    "   1  the servo did not answer (dxl), or another runtime error\n"
    "   2  bad command line (unknown command or option, bad option value)\n"
    "  12  ik: the target was not reached (best effort)\n"
    "  31  input error: unreadable or malformed files (URDF, arm or camera config, images,\n"
    "      YOLO model files that do not fit together), an output file not written\n"
    "  32  device or protocol error (serial I/O, corrupt replies, refusals)\n"
    "  34  feature not in this build (e.g. the Kinect without libfreenect)\n";

void print_usage(std::ostream& out) {
  out << "usage: robot <command> [options]\n\ncommands:\n";
  for (const auto& [name, command] : lookahead::robot::app::command_registry()) {
    out << "  " << name << std::string(name.size() < 10 ? 10 - name.size() : 1, ' ')
        << command.summary << "\n";
  }
  out << "\n`robot <command> --help` describes a command's options; `robot --version` prints\n"
         "the version and git revision.\n\n"
      << kExitCodeTable;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    print_usage(std::cerr);
    return kExitUsage;
  }
  const std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    print_usage(std::cout);
    return 0;
  }
  if (name == "--version") {
    std::cout << lookahead::support::version_line("robot") << "\n";
    return 0;
  }
  auto& registry = lookahead::robot::app::command_registry();
  auto it = registry.find(name);
  if (it == registry.end()) {
    std::cerr << "robot: unknown command '" << name << "'\n";
    print_usage(std::cerr);
    return kExitUsage;
  }
  std::vector<std::string> args(argv + 2, argv + argc);
  try {
    const int code = it->second.run(args);
    // What a command printed must have reached standard output (not /dev/full).
    lookahead::support::finish_stdout();
    return code;
  } catch (const std::exception& error) {
    std::cerr << "robot " << name << ": error: " << error.what() << "\n";
    return kExitError;
  }
}
