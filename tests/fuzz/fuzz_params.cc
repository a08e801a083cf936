// libFuzzer target: the planner parameter reader (its includes resolved
// relative to experiments/ablations, as an ablation's parameter file, so
// that the seed corpus' "../presets/..." resolve; then ReadPlannerParams,
// every section) on arbitrary text.  Bad input must end in an InputError.
#include <cstddef>
#include <cstdint>
#include <string>

#include "framework/input_error.h"
#include "framework/yaml_include.h"
#include "framework/yaml_util.h"
#include "planners/planner_factory.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    mpteb::ReadPlannerParams(
        mpteb::ResolveYamlIncludes(mpteb::ParseYaml(text, "fuzz.yaml"),
                                   MPTEB_SOURCE_DIR "/experiments/ablations",
                                   "fuzz.yaml"),
        "fuzz.yaml");
  } catch (const mpteb::InputError&) {
  }
  return 0;
}
