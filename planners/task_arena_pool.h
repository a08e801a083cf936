#ifndef MPTEB_PLANNERS_TASK_ARENA_POOL_H_
#define MPTEB_PLANNERS_TASK_ARENA_POOL_H_

// TBB task arenas that outlive the planners using them.
//
// oneTBB 2021.8 (Debian 12) never frees a tbb::task_arena's internal arena
// once it has run work: it stays in the scheduler's ("market's") list of
// arenas, about 7 KB each, and every change of the workers' demand walks
// that list (market::update_allotment).  A process that creates an arena
// per planning call therefore grows by ~7 KB and a little time per call
// for ever (measured: hteb's median planning time 0.87 -> 5.04 ms over a
// 300-episode experiment, RSS 906 MB after 1000 episodes).  Arenas are
// therefore leased from a process-wide pool and returned when the planner
// is destroyed: a process makes at most as many arenas as planners live
// at once, whatever the number of episodes.

#include <functional>
#include <memory>

namespace mpteb {

class PooledTaskArena {
 public:
  // An arena of `concurrency` threads (the calling thread among them),
  // taken from the pool or made when the pool has none free of that size.
  static std::unique_ptr<PooledTaskArena> Acquire(int concurrency);
  // Returns the arena to the pool.
  ~PooledTaskArena();
  PooledTaskArena(const PooledTaskArena&) = delete;
  PooledTaskArena& operator=(const PooledTaskArena&) = delete;

  // Runs `work` inside the arena (tbb::task_arena::execute): parallel
  // algorithms and task groups in it use at most concurrency() threads.
  void Execute(const std::function<void()>& work);
  int concurrency() const { return concurrency_; }

  // Arenas this process has made so far (for tests).
  static int ArenasCreated();

  struct Arena;  // opaque: the pool's tbb::task_arena

 private:
  PooledTaskArena(int concurrency, Arena* arena)
      : concurrency_(concurrency), arena_(arena) {}

  int concurrency_;
  Arena* arena_;  // owned by the pool
};

}  // namespace mpteb

#endif  // MPTEB_PLANNERS_TASK_ARENA_POOL_H_
