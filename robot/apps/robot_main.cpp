// The `robot` program: dispatches to the subcommands the components registered.
#include <iostream>

#include "command_registry.hpp"
#include "lookahead/support/output_file.hpp"
#include "lookahead/support/version.hpp"

namespace {

void print_usage(std::ostream& out) {
  out << "usage: robot <command> [options]\n\ncommands:\n";
  for (const auto& [name, command] : lookahead::robot::app::command_registry()) {
    out << "  " << name << std::string(name.size() < 10 ? 10 - name.size() : 1, ' ')
        << command.summary << "\n";
  }
  out << "\n`robot <command> --help` describes a command's options; `robot --version` prints\n"
         "the version and git revision.\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    print_usage(std::cerr);
    return 2;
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
    return 2;
  }
  std::vector<std::string> args(argv + 2, argv + argc);
  try {
    const int code = it->second.run(args);
    // What a command printed must have reached standard output (not /dev/full).
    lookahead::support::finish_stdout();
    return code;
  } catch (const std::exception& error) {
    std::cerr << "robot " << name << ": error: " << error.what() << "\n";
    return 1;
  }
}
