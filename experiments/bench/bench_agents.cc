// Agent-model benchmarks: one ORCA velocity (agents/orca.h) in a crowd.

#include <cmath>
#include <random>
#include <vector>

#include "agents/orca.h"
#include "benchmark/benchmark.h"

namespace mpteb {
namespace agents {
namespace {

// range(0) agents placed uniformly in a square of about 1.5 m^2 per agent
// (seeded), walking in random directions at up to 1 m/s; one call for the
// first agent, with the others as candidates and CrowdNav's parameters
// (max_neighbors 10).  No obstacles.
void BM_OrcaVelocity(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  std::mt19937 rng(42);
  const double half_side = 0.5 * std::sqrt(1.5 * n);
  std::uniform_real_distribution<double> coordinate(-half_side, half_side);
  std::uniform_real_distribution<double> speed(-0.7, 0.7);
  std::vector<OrcaAgent> agents(n);
  for (OrcaAgent& a : agents) {
    a.position = Eigen::Vector2d(coordinate(rng), coordinate(rng));
    a.velocity = Eigen::Vector2d(speed(rng), speed(rng));
  }
  const OrcaAgent self = agents[0];
  const std::vector<OrcaAgent> others(agents.begin() + 1, agents.end());
  const Eigen::Vector2d preferred = -self.position.normalized();
  const OrcaObstacles obstacles;
  const OrcaParams params;
  OrcaScratch scratch;
  Eigen::Vector2d v;
  for (auto _ : state) {
    v = OrcaVelocity(self, preferred, 1.0, others, obstacles, params, 0.05,
                     &scratch);
    // The pointer, not the vector: see BM_ChainOptimization on Debian's
    // Google Benchmark and doubles.
    benchmark::DoNotOptimize(v.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_OrcaVelocity)->Arg(20)->Arg(50)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace agents
}  // namespace mpteb
