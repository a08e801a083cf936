#include "planners/task_arena_pool.h"

#include <atomic>
#include <memory>
#include <vector>

#include "gtest/gtest.h"
#include "oneapi/tbb/parallel_for.h"
#include "planners/homotopy_planner.h"

namespace mpteb {
namespace {

TEST(TaskArenaPoolTest, ReturnedArenasAreReused) {
  { auto warm = PooledTaskArena::Acquire(3); }
  const int before = PooledTaskArena::ArenasCreated();
  for (int i = 0; i < 100; ++i) {
    auto arena = PooledTaskArena::Acquire(3);
    EXPECT_EQ(arena->concurrency(), 3);
  }
  EXPECT_EQ(PooledTaskArena::ArenasCreated(), before);
}

TEST(TaskArenaPoolTest, LiveLeasesGetTheirOwnArenas) {
  const int before = PooledTaskArena::ArenasCreated();
  std::vector<std::unique_ptr<PooledTaskArena>> live;
  for (int i = 0; i < 3; ++i) live.push_back(PooledTaskArena::Acquire(5));
  EXPECT_EQ(PooledTaskArena::ArenasCreated(), before + 3);
  live.clear();
  for (int i = 0; i < 3; ++i) live.push_back(PooledTaskArena::Acquire(5));
  EXPECT_EQ(PooledTaskArena::ArenasCreated(), before + 3);
}

TEST(TaskArenaPoolTest, ExecuteRunsTheWork) {
  auto arena = PooledTaskArena::Acquire(2);
  std::atomic<int> sum{0};
  arena->Execute([&] { tbb::parallel_for(0, 100, [&](int i) { sum += i; }); });
  EXPECT_EQ(sum.load(), 4950);
}

// An experiment makes a planner per episode: planners made one after the
// other share one arena.
TEST(TaskArenaPoolTest, PlannersMadeInTurnShareOneArena) {
  { HomotopyTebPlanner first(TebConfig(), nullptr, 2); }
  const int before = PooledTaskArena::ArenasCreated();
  for (int i = 0; i < 50; ++i)
    HomotopyTebPlanner planner(TebConfig(), nullptr, 2);
  EXPECT_EQ(PooledTaskArena::ArenasCreated(), before);
  // One thread needs no arena.
  HomotopyTebPlanner single(TebConfig(), nullptr, 1);
  EXPECT_EQ(PooledTaskArena::ArenasCreated(), before);
}

}  // namespace
}  // namespace mpteb
