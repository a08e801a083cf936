// libFuzzer target: the simulator's scenario reader (sim/scenario.h) on
// arbitrary text.  Bad input must end in an InputError, nothing else.
#include <cstddef>
#include <cstdint>
#include <string>

#include "framework/input_error.h"
#include "framework/yaml_util.h"
#include "sim/scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const mpteb::sim::Scenario scenario = mpteb::sim::ParseScenario(
        mpteb::ParseYaml(text, "fuzz.yaml"), "fuzz.yaml",
        MPTEB_SOURCE_DIR "/experiments/scenarios/sim_examples");
    mpteb::sim::ValidateScenario(scenario);
  } catch (const mpteb::InputError&) {
  }
  return 0;
}
