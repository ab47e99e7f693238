// libFuzzer entry point for URDF loading: the depth check, urdfdom's parser and the chain
// walk from link "base" to link "tip". Bad input ends in a ModelError; nothing may crash.

#include <cstdint>
#include <string>

#include "lookahead/robot/kinematics/chain_model.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  try {
    const auto model =
        lookahead::robot::kinematics::load_chain_from_string(input, "base", "tip", "fuzz.urdf");
    (void)model.middle_configuration();
  } catch (const lookahead::robot::kinematics::ModelError&) {
  }
  return 0;
}
