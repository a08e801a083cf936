#include "planners/task_arena_pool.h"

#include <map>
#include <mutex>
#include <vector>

#include "glog/logging.h"
#include "oneapi/tbb/task_arena.h"

namespace mpteb {

struct PooledTaskArena::Arena {
  explicit Arena(int concurrency) : arena(concurrency) {}
  tbb::task_arena arena;
};

namespace {

struct Pool {
  std::mutex mutex;
  // Free arenas by concurrency.
  std::map<int, std::vector<PooledTaskArena::Arena*>> free;
  int created = 0;
};

// Never destroyed: the arenas stay valid until the process ends (tearing
// them down during static destruction could run after TBB's own).
Pool& ThePool() {
  static Pool* pool = new Pool;
  return *pool;
}

}  // namespace

std::unique_ptr<PooledTaskArena> PooledTaskArena::Acquire(int concurrency) {
  CHECK_GE(concurrency, 1);
  Pool& pool = ThePool();
  Arena* arena = nullptr;
  {
    std::lock_guard<std::mutex> lock(pool.mutex);
    std::vector<Arena*>& free = pool.free[concurrency];
    if (!free.empty()) {
      arena = free.back();
      free.pop_back();
    } else {
      ++pool.created;
    }
  }
  if (arena == nullptr) arena = new Arena(concurrency);
  return std::unique_ptr<PooledTaskArena>(
      new PooledTaskArena(concurrency, arena));
}

PooledTaskArena::~PooledTaskArena() {
  Pool& pool = ThePool();
  std::lock_guard<std::mutex> lock(pool.mutex);
  pool.free[concurrency_].push_back(arena_);
}

void PooledTaskArena::Execute(const std::function<void()>& work) {
  arena_->arena.execute(work);
}

int PooledTaskArena::ArenasCreated() {
  Pool& pool = ThePool();
  std::lock_guard<std::mutex> lock(pool.mutex);
  return pool.created;
}

}  // namespace mpteb
