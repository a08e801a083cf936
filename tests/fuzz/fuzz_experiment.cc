// libFuzzer target: the experiment file reader (ParseExperiment) on
// arbitrary text, relative to experiments/ablations (so that the seed
// corpus' "../table1_params.yaml" resolves).  Bad input must end in an
// InputError.
#include <cstddef>
#include <cstdint>
#include <string>

#include "experiments/experiment.h"
#include "framework/input_error.h"
#include "framework/yaml_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const mpteb::ExperimentSpec spec = mpteb::ParseExperiment(
        mpteb::ParseYaml(text, "fuzz.yaml"), "fuzz.yaml",
        MPTEB_SOURCE_DIR "/experiments/ablations");
    // The grid itself, when it stays small.
    if (spec.seeds.size() * spec.scenario_files.size() *
            spec.planners.size() * spec.variants.size() <
        10000) {
      mpteb::ExpandGrid(spec);
    }
  } catch (const mpteb::InputError&) {
  }
  return 0;
}
