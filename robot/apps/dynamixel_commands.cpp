// `robot dxl ...` and `robot dxl-sim`: thin command-line front ends of the Dynamixel driver
// and simulator. Exit codes (the table is in robot_main.cpp and the README): 0 ok, 1 the servo
// did not answer, 2 bad command line, 31 configuration errors, 32 device or protocol errors
// (I/O, corrupt replies, refusals).
#include <signal.h>

#include <boost/program_options.hpp>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "command_registry.hpp"
#include "lookahead/robot/dynamixel/arm_config.hpp"
#include "lookahead/robot/dynamixel/bus.hpp"
#include "lookahead/robot/dynamixel/control_table.hpp"
#include "lookahead/robot/dynamixel/errors.hpp"
#include "lookahead/robot/dynamixel/pty_simulator.hpp"
#include "lookahead/robot/dynamixel/serial_port.hpp"
#include "lookahead/support/option_values.hpp"
#include "usage_error.hpp"

namespace po = boost::program_options;
namespace dxl = lookahead::robot::dynamixel;

namespace {

using lookahead::robot::app::kExitUsage;
using lookahead::robot::app::UsageError;
constexpr int kExitNoAnswer = 1;
constexpr int kExitConfig = 31;
constexpr int kExitDevice = 32;

long parse_integer(const std::string& text, const std::string& what, long lo, long hi) {
  try {
    std::size_t used = 0;
    const long value = std::stol(text, &used, 0);  // decimal or 0x hex
    if (used != text.size()) throw std::invalid_argument(text);
    if (value < lo || value > hi) {
      throw UsageError(what + ": " + text + " outside " + std::to_string(lo) + ".." +
                       std::to_string(hi));
    }
    return value;
  } catch (const UsageError&) {
    throw;
  } catch (const std::exception&) {
    throw UsageError(what + ": '" + text + "' is not an integer");
  }
}

int exit_code(const dxl::DynamixelError& error) {
  switch (error.kind()) {
    case dxl::ErrorKind::Timeout:
      return kExitNoAnswer;
    case dxl::ErrorKind::Config:
      return kExitConfig;
    case dxl::ErrorKind::OutOfRange:
      return kExitUsage;
    default:
      return kExitDevice;
  }
}

// Runs a command body, turning errors into a message and an exit code.
template <typename F>
int run_reporting(const char* name, F&& body) {
  try {
    return body();
  } catch (const UsageError& error) {
    std::cerr << "robot " << name << ": " << error.what() << "\n";
    return kExitUsage;
  } catch (const po::error& error) {
    std::cerr << "robot " << name << ": " << error.what() << "\n";
    return kExitUsage;
  } catch (const dxl::DynamixelError& error) {
    std::cerr << "robot " << name << ": " << dxl::to_string(error.kind()) << ": " << error.what()
              << "\n";
    return exit_code(error);
  }
}

// `dxl read` and `dxl write` at --addr of servo `id` (an ID write goes through change_id).
int read_or_write(dxl::Bus& bus, const po::variables_map& vm, const std::string& action,
                  std::uint8_t id) {
  const auto model_of = [&](std::uint8_t servo) -> std::optional<dxl::Model> {
    const dxl::Bytes data = bus.read(servo, 0, 2);
    return dxl::model_from_number(static_cast<std::uint16_t>(data[0] | (data[1] << 8)));
  };
  if (action != "read" && action != "write") throw UsageError("unknown action '" + action + "'");
  if (!vm.count("addr")) throw UsageError("missing --addr");
  const std::string addr_text = vm["addr"].as<std::string>();
  const std::optional<dxl::Model> model = model_of(id);
  const dxl::RegisterInfo* info = nullptr;
  long address = 0;
  if (!addr_text.empty() && std::isalpha(static_cast<unsigned char>(addr_text[0]))) {
    if (!model) throw UsageError("register names need a known model; use a numeric --addr");
    info = dxl::find_register(*model, addr_text);
    if (!info)
      throw UsageError(std::string(dxl::to_string(*model)) + " has no register '" + addr_text +
                       "'");
    address = info->address;
  } else {
    address = parse_integer(addr_text, "--addr", 0, 255);
    if (model) info = dxl::register_at(*model, static_cast<std::uint8_t>(address));
  }
  long size = info ? info->size : 1;
  if (vm.count("size")) size = parse_integer(vm["size"].as<std::string>(), "--size", 1, 2);
  if (info && size != info->size) {
    throw UsageError(std::string(info->name) + " is " + std::to_string(info->size) +
                     " byte(s), not " + std::to_string(size));
  }
  if (action == "read") {
    const dxl::Bytes data =
        bus.read(id, static_cast<std::uint8_t>(address), static_cast<std::uint8_t>(size));
    const long value = size == 1 ? data[0] : (data[0] | (data[1] << 8));
    std::cout << "ID " << int(id) << " addr " << address;
    if (info) std::cout << " (" << info->name << ")";
    std::cout << " = " << value;
    if (info && !info->unit.empty()) std::cout << " [" << info->unit << "]";
    std::cout << "\n";
    return 0;
  }
  if (!vm.count("value")) throw UsageError("missing --value");
  const long value =
      parse_integer(vm["value"].as<std::string>(), "--value", 0, size == 1 ? 255 : 65535);
  if (info) {
    if (info->access == dxl::Access::ReadOnly)
      throw UsageError(std::string(info->name) + " is read-only");
    dxl::check_raw_range(*model, *info, value);
  }
  if (address == 3 && size == 1) {  // the ID: awaited under the new ID, never a duplicate
    if (value > dxl::kMaxId) throw UsageError("--value: an ID is 0..253");
    bus.change_id(id, static_cast<std::uint8_t>(value));
    std::cout << "ID " << int(id) << " is now ID " << value << "\n";
    return 0;
  }
  dxl::Bytes data = {static_cast<std::uint8_t>(value & 0xFF)};
  if (size == 2) data.push_back(static_cast<std::uint8_t>(value >> 8));
  bus.write(id, static_cast<std::uint8_t>(address), data);
  std::cout << "ID " << int(id) << " addr " << address << " <- " << value << "\n";
  return 0;
}

const char* kDxlUsage =
    "usage: robot dxl ping|read|write|scan --port DEV [--baud B] [--id N]\n"
    "                 [--addr A|NAME --size S --value V] [--latency-ms T] [--retries R]\n"
    "  ping   ping servo --id; prints its model\n"
    "  read   read --size bytes (1 or 2) at --addr; --addr may be a register name\n"
    "         (e.g. present_temperature), then the size is the register's\n"
    "  write  write --value at --addr; range-checked against the servo's control table\n"
    "  scan   ping IDs 0..253 and list the servos that answer\n"
    "exit codes: 0 ok, 1 no answer, 2 bad command line, 31 configuration, 32 device/protocol\n";

// Boost reads "nan" and "inf" as doubles: range-check before any value reaches the bus.
double checked_baud(const po::variables_map& vm) {
  const double baud = vm["baud"].as<double>();
  if (!(std::isfinite(baud) && baud > 0)) throw UsageError("--baud must be a positive number");
  return baud;
}

dxl::BusOptions checked_bus_options(const po::variables_map& vm) {
  const double latency_ms = vm["latency-ms"].as<double>();
  const int retries = vm["retries"].as<int>();
  if (!(latency_ms >= 0 && latency_ms <= 1000)) throw UsageError("--latency-ms must be in 0..1000");
  if (retries < 0 || retries > 10) throw UsageError("--retries must be in 0..10");
  dxl::BusOptions options;
  options.retries = retries;
  options.latency = std::chrono::microseconds(static_cast<long>(latency_ms * 1000));
  return options;
}

int run_dxl(const std::vector<std::string>& args) {
  return run_reporting("dxl", [&]() -> int {
    po::options_description options("options");
    options.add_options()("help,h", "this help")("port", po::value<std::string>(),
                                                 "serial device or pty")(
        "baud", po::value<double>()->default_value(1000000), "bits per second")(
        "id", po::value<std::string>(), "servo ID 0..253")(
        "addr", po::value<std::string>(), "control table address or register name")(
        "size", po::value<std::string>(), "1 or 2 bytes")("value", po::value<std::string>(),
                                                          "value to write")(
        "latency-ms", po::value<double>()->default_value(20),
        "reply allowance beyond the wire time")("retries", po::value<int>()->default_value(2),
                                                "extra attempts after a timeout")(
        "action", po::value<std::string>(), "ping, read, write or scan");
    po::positional_options_description positional;
    positional.add("action", 1);
    po::variables_map vm;
    po::store(po::command_line_parser(args).options(options).positional(positional).run(), vm);
    po::notify(vm);
    if (vm.count("help")) {
      std::cout << kDxlUsage << options;
      return 0;
    }
    if (!vm.count("action"))
      throw UsageError("missing action (ping, read, write or scan)\n" + std::string(kDxlUsage));
    if (!vm.count("port")) throw UsageError("missing --port");
    const std::string action = vm["action"].as<std::string>();
    dxl::BusOptions bus_options = checked_bus_options(vm);
    dxl::SerialPort port(vm["port"].as<std::string>(), checked_baud(vm));
    if (action == "scan") {
      bus_options.retries = 0;
      if (vm["latency-ms"].defaulted()) bus_options.latency = std::chrono::milliseconds(5);
    }
    dxl::Bus bus(port, bus_options);
    auto describe = [&](std::uint8_t id) {
      const dxl::Bytes data = bus.read(id, 0, 3);
      const auto number = static_cast<std::uint16_t>(data[0] | (data[1] << 8));
      const auto model = dxl::model_from_number(number);
      std::ostringstream out;
      out << "ID " << int(id) << ": "
          << (model ? std::string(dxl::to_string(*model)) : "unknown model") << " (model number "
          << number << ", firmware " << int(data[2]) << ")";
      if (const std::uint8_t alarms = bus.alarms(id))
        out << " alarms: " << dxl::describe_errors(alarms);
      return out.str();
    };
    if (action == "scan") {
      int found = 0;
      for (int id = 0; id <= dxl::kMaxId; ++id) {
        if (bus.ping(static_cast<std::uint8_t>(id))) {
          std::cout << describe(static_cast<std::uint8_t>(id)) << "\n";
          ++found;
        }
      }
      std::cout << found << " servo(s) found at " << std::fixed << std::setprecision(0)
                << port.baud() << " bps\n";
      return 0;
    }
    if (!vm.count("id")) throw UsageError("missing --id");
    const auto id = static_cast<std::uint8_t>(
        parse_integer(vm["id"].as<std::string>(), "--id", 0, dxl::kMaxId));
    if (action == "ping") {
      if (!bus.ping(id)) {
        std::cerr << "robot dxl: no answer from ID " << int(id) << "\n";
        return kExitNoAnswer;
      }
      std::cout << describe(id) << "\n";
      return 0;
    }
    return read_or_write(bus, vm, action, id);
  });
}

const char* kSimUsage =
    "usage: robot dxl-sim [--config FILE] [--drop ID:P] [--corrupt ID:P] [--delay ID:MS]\n"
    "                     [--dead ID] [--seed S]\n"
    "Simulates the servo chain on a pseudo-terminal: prints the pty's path alone on the first\n"
    "line, then serves until killed (SIGINT/SIGTERM). Default chain: the thesis arm, IDs 1-7\n"
    "(MX-28, MX-106, MX-106, MX-64, MX-64, AX-18A, AX-18A) at 1 Mbps. With --config, the\n"
    "arm configuration file's joints and its \"simulation\" section.\n"
    "Faults (repeatable): --drop/--corrupt ID:probability, --delay ID:milliseconds, --dead ID.\n";

std::pair<std::uint8_t, double> parse_fault(const std::string& text, const std::string& what) {
  const auto colon = text.find(':');
  if (colon == std::string::npos) throw UsageError(what + " expects ID:VALUE, got '" + text + "'");
  const auto id =
      static_cast<std::uint8_t>(parse_integer(text.substr(0, colon), what + " ID", 0, dxl::kMaxId));
  try {
    // Probabilities are 0..1, delays at most ten seconds.
    return {id, lookahead::support::parse_finite(text.substr(colon + 1), what, 0.0, 10000.0)};
  } catch (const lookahead::support::OptionValueError& error) {
    throw UsageError(error.what());
  }
}

int run_dxl_sim(const std::vector<std::string>& args) {
  return run_reporting("dxl-sim", [&]() -> int {
    po::options_description options("options");
    options.add_options()("help,h", "this help")("config", po::value<std::string>(),
                                                 "arm configuration (JSON)")(
        "drop", po::value<std::vector<std::string>>(), "ID:probability of a dropped reply")(
        "corrupt", po::value<std::vector<std::string>>(), "ID:probability of a corrupted reply")(
        "delay", po::value<std::vector<std::string>>(), "ID:milliseconds added to each reply")(
        "dead", po::value<std::vector<std::string>>(), "ID of a servo that never answers")(
        "seed", po::value<std::string>(), "seed of the fault injection RNG (0..4294967295)");
    po::variables_map vm;
    po::store(po::command_line_parser(args).options(options).run(), vm);
    po::notify(vm);
    if (vm.count("help")) {
      std::cout << kSimUsage << options;
      return 0;
    }
    dxl::SimulatorConfig config =
        vm.count("config")
            ? dxl::SimulatorConfig::from_arm(dxl::load_arm_config(vm["config"].as<std::string>()))
            : dxl::SimulatorConfig::thesis_arm();
    if (vm.count("seed")) {
      try {
        config.seed = static_cast<std::uint32_t>(lookahead::support::parse_integer(
            vm["seed"].as<std::string>(), "--seed", 0, 4294967295LL));
      } catch (const lookahead::support::OptionValueError& error) {
        throw UsageError(error.what());
      }
    }
    std::map<std::uint8_t, dxl::FaultConfig> faults;
    auto each = [&](const char* name, auto&& apply) {
      if (!vm.count(name)) return;
      for (const std::string& text : vm[name].as<std::vector<std::string>>()) apply(text);
    };
    each("drop", [&](const std::string& t) {
      auto [id, p] = parse_fault(t, "--drop");
      faults[id].drop_probability = p;
    });
    each("corrupt", [&](const std::string& t) {
      auto [id, p] = parse_fault(t, "--corrupt");
      faults[id].corrupt_probability = p;
    });
    each("delay", [&](const std::string& t) {
      auto [id, ms] = parse_fault(t, "--delay");
      faults[id].delay = std::chrono::microseconds(static_cast<long>(ms * 1000));
    });
    each("dead", [&](const std::string& t) {
      faults[static_cast<std::uint8_t>(parse_integer(t, "--dead", 0, dxl::kMaxId))].dead = true;
    });
    for (const auto& [id, fault] : faults) {
      if (fault.drop_probability < 0 || fault.drop_probability > 1 ||
          fault.corrupt_probability < 0 || fault.corrupt_probability > 1) {
        throw UsageError("fault probabilities must lie in 0..1");
      }
    }
    // Block the stop signals before the serving thread starts, so only sigwait sees them.
    sigset_t stop_signals;
    sigemptyset(&stop_signals);
    sigaddset(&stop_signals, SIGINT);
    sigaddset(&stop_signals, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);
    dxl::PtySimulator sim(std::move(config));
    sim.with_chain([&](dxl::SimulatedChain& chain) {
      for (const auto& [id, fault] : faults) chain.set_fault(id, fault);
    });
    std::cout << sim.slave_path() << std::endl;
    int signal_number = 0;
    sigwait(&stop_signals, &signal_number);
    sim.stop();
    return 0;
  });
}

const lookahead::robot::app::CommandRegistrar dxl_command{
    "dxl", "talk to Dynamixel servos: ping, read, write, scan", &run_dxl};
const lookahead::robot::app::CommandRegistrar dxl_sim_command{
    "dxl-sim", "simulate the arm's servo chain on a pseudo-terminal", &run_dxl_sim};

}  // namespace
