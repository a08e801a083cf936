// Runs MP-TEB with the no_cut_in_front term registered beside the built-in
// terms: one closed-loop episode of the scenario per parameter file, and
// what the optimiser's per-edge-type breakdown says of the term over the
// episode's planning calls.  The files switch the term on and off:
//
//   custom_term_episode SCENARIO.yaml term_on.yaml term_off.yaml

#include <cstdio>
#include <stdexcept>

#include "experiments/episode.h"
#include "framework/yaml_include.h"
#include "no_cut_in_front.h"
#include "terms/builtin_terms.h"

namespace {

// [count]
// The term's edges and cost summed over the episode's planning calls (each
// call's chosen band after its last solve), and the calls it was in.
struct TermUse {
  int edges = 0;
  double cost = 0.0;
  int cycles = 0;
};

TermUse UseOf(const mpteb::EpisodeResult& result, const char* edge_type) {
  TermUse use;
  for (const mpteb::CycleRecord& cycle : result.cycles) {
    const auto edges = cycle.edges_per_type.find(edge_type);
    if (edges == cycle.edges_per_type.end() || edges->second == 0) continue;
    use.edges += edges->second;
    use.cost += cycle.cost_per_edge_type.at(edge_type);
    ++use.cycles;
  }
  return use;
}
// [count]

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s SCENARIO.yaml PARAMS.yaml...\n", argv[0]);
    return 2;
  }
  // [registry]
  mpteb::TermRegistry terms;
  mpteb::RegisterBuiltinTerms(&terms);
  no_cut::RegisterNoCutInFront(&terms);
  // [registry]
  try {
    for (int i = 2; i < argc; ++i) {
      // [episode]
      mpteb::EpisodeOptions options;
      options.scenario_file = argv[1];
      options.planner = "mpteb";
      options.seed = 1;
      options.params = mpteb::LoadYamlFileWithIncludes(argv[i]);
      options.params_source = argv[i];
      options.terms = &terms;
      const mpteb::EpisodeResult result = mpteb::RunEpisode(options);
      // [episode]
      const TermUse use = UseOf(result, no_cut::EdgeNoCutInFront::kName);
      std::printf(
          "%s: no_cut_in_front edges %d in %d of %zu planning calls, cost "
          "%.4g; success %g, total_time_s %.2f, min_hr_center_m %.3f\n",
          argv[i], use.edges, use.cycles, result.cycles.size(), use.cost,
          result.Metric("success"), result.Metric("total_time_s"),
          result.Metric("min_hr_center_m"));
    }
  } catch (const std::exception& e) {
    // mpteb::InputError: a bad file, naming it and the key.
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
