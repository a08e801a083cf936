#include "planners/homotopy_planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <utility>

#include "glog/logging.h"
#include "oneapi/tbb/parallel_for.h"
#include "oneapi/tbb/task_group.h"
#include "planners/band_checks.h"
#include "planners/initial_path.h"
#include "planners/meeting_point.h"
#include "planners/task_arena_pool.h"
#include "planners/teb_planner.h"

namespace mpteb {
namespace {

std::vector<Eigen::Vector2d> BandPoints(const TimedElasticBand& band) {
  std::vector<Eigen::Vector2d> points;
  points.reserve(band.NumPoses());
  for (const VertexPose* p : band.poses()) points.push_back(p->position());
  return points;
}

// The request's initial plan: the global plan between start and goal, or
// the straight line.
std::vector<Eigen::Vector2d> InitialPlan(const PlanRequest& request) {
  std::vector<Eigen::Vector2d> plan = {request.start.position()};
  if (request.global_plan.size() >= 2) {
    for (size_t i = 1; i + 1 < request.global_plan.size(); ++i) {
      plan.push_back(request.global_plan[i].position());
    }
  }
  plan.push_back(request.goal.position());
  return plan;
}

// The outer iterations [(*progress)[j], last[j]) of every band j, as tasks
// for the threads that call Work(): step(j, i) runs iteration i, and the
// iterations done are counted in *progress; a band stops at its first
// failed step ((*failed)[j]).  One task is one outer iteration, taken
// first-in first-out and its successor queued at the back, so the bands
// interleave: 5 bands of 4 iterations on 2 threads take 10 iteration
// times, where one task per band takes 12 (3 bands on one thread).  A
// worker that finds the queue empty asks `idle` (under the lock; busy[j]:
// band j is running) for a band to give one more iteration beyond its
// last[j], or -1 to leave.  Each band's iterations run in order, so a
// band's result is the same on any number of threads; which bands idle
// workers continue depends on timing.
class OuterIterations {
 public:
  using Step = std::function<bool(size_t, int)>;
  using Idle = std::function<int(const std::vector<char>& busy)>;

  // running >= 0: that band's iteration (*progress)[running] was started
  // outside before the queue existed; Ran() counts it when it ends.
  OuterIterations(std::vector<int> last, Step step, std::vector<int>* progress,
                  std::vector<char>* failed, Idle idle = nullptr,
                  int running = -1)
      : last_(std::move(last)),
        step_(std::move(step)),
        idle_(std::move(idle)),
        progress_(progress),
        failed_(failed) {
    const size_t bands = last_.size();
    CHECK_EQ(progress_->size(), bands);
    CHECK_EQ(failed_->size(), bands);
    CHECK_LT(running, static_cast<int>(bands));
    busy_.assign(bands, 0);
    for (size_t j = 0; j < bands; ++j) {
      if ((*failed_)[j] || (*progress_)[j] >= last_[j]) continue;
      if (static_cast<int>(j) == running) {
        busy_[j] = 1;
      } else {
        queue_.emplace_back(j, (*progress_)[j]);
      }
    }
  }

  // Tasks ready at the start: more threads than these have nothing to do.
  int Queued() const { return static_cast<int>(queue_.size()); }

  // Band j's iteration i, run outside, ended (ok: it succeeded).
  void Ran(size_t j, int i, bool ok) {
    std::lock_guard<std::mutex> lock(mutex_);
    CHECK(busy_[j]);
    Count(j, i, ok);
  }

  // Runs tasks until there are none left for this thread.
  void Work() {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      std::pair<size_t, int> task;
      if (!queue_.empty()) {
        task = queue_.front();
        queue_.pop_front();
      } else if (idle_) {
        const int j = idle_(busy_);
        if (j < 0) return;
        task = {static_cast<size_t>(j), (*progress_)[j]};
      } else {
        return;
      }
      const auto [j, i] = task;
      busy_[j] = 1;
      lock.unlock();
      const bool ok = step_(j, i);
      lock.lock();
      Count(j, i, ok);
    }
  }

 private:
  // Under the lock: band j's iteration i has ended.
  void Count(size_t j, int i, bool ok) {
    busy_[j] = 0;
    if (ok) {
      (*progress_)[j] = i + 1;
    } else {
      (*failed_)[j] = 1;
    }
    if (ok && i + 1 < last_[j]) queue_.emplace_back(j, i + 1);
  }

  const std::vector<int> last_;
  const Step step_;
  const Idle idle_;
  std::vector<int>* progress_;
  std::vector<char>* failed_;
  std::mutex mutex_;
  std::deque<std::pair<size_t, int>> queue_;
  std::vector<char> busy_;
};

// Runs `iterations`' tasks on up to arena->concurrency() threads (one
// when arena is null).
void RunOuterIterations(OuterIterations* iterations, PooledTaskArena* arena) {
  const int threads = arena == nullptr ? 1 : arena->concurrency();
  const int workers = std::min(threads, std::max(iterations->Queued(), 1));
  if (workers <= 1) {
    iterations->Work();
    return;
  }
  arena->Execute(
      [&] { tbb::parallel_for(0, workers, [&](int) { iterations->Work(); }); });
}

// SelectCandidate's rule for which candidates take part, and the cost they
// are compared by (not finite: last).
bool Selectable(const CandidateBand& c) {
  return c.solver_ok && !c.collides && !c.duplicate && !c.screened_out;
}
double SelectionKey(const CandidateBand& c) {
  return std::isfinite(c.selection_cost)
             ? c.selection_cost
             : std::numeric_limits<double>::infinity();
}

}  // namespace

std::string CandidateBand::Status() const {
  if (chosen) return collides ? "chosen collides" : "chosen";
  if (!solver_ok) return "solver-failed";
  if (collides) return "collides";
  if (duplicate) return "duplicate";
  if (screened_out) return "screened-out";
  return "candidate";
}

int SelectCandidate(const TebConfig& config,
                    std::vector<CandidateBand>* candidates) {
  CHECK(candidates != nullptr);
  int best = -1;
  double best_cost = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < candidates->size(); ++i) {
    CandidateBand& c = (*candidates)[i];
    c.chosen = false;
    // teb's selectBestTeb: the class in use keeps its cost times the
    // hysteresis, else the class of the initial plan is favoured.
    double factor = 1.0;
    if (c.current_class) {
      factor = config.selection_cost_hysteresis;
    } else if (c.initial_plan_class) {
      factor = config.selection_prefer_initial_plan;
    }
    c.selection_cost = c.cost * factor;
    if (!Selectable(c)) continue;
    const double cost = SelectionKey(c);
    if (best < 0 || cost < best_cost) {
      best = static_cast<int>(i);
      best_cost = cost;
    }
  }
  if (best >= 0) (*candidates)[best].chosen = true;
  return best;
}

void MarkDuplicateClasses(std::vector<CandidateBand>* candidates) {
  CHECK(candidates != nullptr);
  std::vector<CandidateBand>& c = *candidates;
  // Per class, the one to keep: usable before not, then the cheapest.
  auto better = [](const CandidateBand& a, const CandidateBand& b) {
    const bool ua = a.solver_ok && !a.collides;
    const bool ub = b.solver_ok && !b.collides;
    if (ua != ub) return ua;
    return a.cost < b.cost;
  };
  for (size_t i = 0; i < c.size(); ++i) c[i].duplicate = false;
  for (size_t i = 0; i < c.size(); ++i) {
    if (c[i].screened_out) continue;
    for (size_t j = 0; j < c.size(); ++j) {
      if (i == j || c[j].screened_out || c[i].signature != c[j].signature) {
        continue;
      }
      // Ties by index, so exactly one of each class stays.
      if (better(c[j], c[i]) || (!better(c[i], c[j]) && j < i)) {
        c[i].duplicate = true;
        break;
      }
    }
  }
}

HomotopyTebPlanner::HomotopyTebPlanner(const TebConfig& config,
                                       const EdgeConfig* edge_config,
                                       int num_threads)
    : config_(config), edge_config_(edge_config), num_threads_(num_threads) {
  CHECK_GE(num_threads_, 1);
  // One arena for the planner's lifetime (task_arena_pool.h: an arena per
  // call made every call slower and the process larger).
  if (num_threads_ > 1) arena_ = PooledTaskArena::Acquire(num_threads_);
}

HomotopyTebPlanner::~HomotopyTebPlanner() = default;

void HomotopyTebPlanner::Reset() {
  for (auto& optimizer : optimizers_) optimizer->Reset();
  has_current_ = false;
  candidates_.clear();
  chosen_ = -1;
  chosen_optimizer_ = -1;
  classes_found_ = 0;
  warm_ran_ahead_ = false;
  stall_.Clear();
}

void HomotopyTebPlanner::SetEdgeHook(TebBandOptimizer::EdgeHook hook) {
  edge_hook_ = std::move(hook);
}

TimedElasticBand* HomotopyTebPlanner::MutableWarmBandForTesting() {
  return has_current_ ? Optimizer(0)->mutable_band() : nullptr;
}

const TimedElasticBand& HomotopyTebPlanner::band() const {
  if (chosen_optimizer_ < 0) return empty_band_;
  return optimizers_[chosen_optimizer_]->band();
}

TebBandOptimizer* HomotopyTebPlanner::Optimizer(int i) {
  while (static_cast<int>(optimizers_.size()) <= i) {
    optimizers_.push_back(std::make_unique<TebBandOptimizer>(&config_));
  }
  return optimizers_[i].get();
}

void HomotopyTebPlanner::AppendPeopleAtMeetingPoints(
    const PlanRequest& request, const std::vector<Eigen::Vector2d>& route,
    Obstacles* obstacles) const {
  // The nominal robot follows `route` (InitialPlan: the global plan from
  // where the robot is now, or the straight line to the goal) at teb's
  // acceleration and speed limits.
  for (const PredictedPerson& p : request.people) {
    const MeetingPoint meeting =
        FindMeetingPoint(p, route, request.start_v, config_.max_vel_x,
                         config_.acc_lim_x, meeting_horizon_);
    Obstacle o =
        Obstacle::Circle(meeting.person.x(), meeting.person.y(), p.radius);
    o.id = p.id;
    obstacles->push_back(o);
  }
}

PlanResult HomotopyTebPlanner::Plan(const PlanRequest& request) {
  const auto start_time = std::chrono::steady_clock::now();
  PlanResult result;
  candidates_.clear();
  chosen_ = -1;
  chosen_optimizer_ = -1;
  classes_found_ = 0;
  warm_ran_ahead_ = false;
  auto finish_time = [&] {
    result.solve_ms = std::chrono::duration<double, std::milli>(
                          std::chrono::steady_clock::now() - start_time)
                          .count();
  };
  if (CheckGoal(request, config_, &result)) {
    finish_time();
    return result;
  }

  Obstacles obstacles = request.obstacles;
  if (config_.include_dynamic_obstacles && people_in_bands_) {
    AppendPeopleAsObstacles(request.people, &obstacles);
  }
  // How a band is set up for this cycle's first outer iteration: a warm
  // one keeps its poses (Prepare below), a new one starts from `path` (or
  // the straight line).
  auto prepare_band = [&](TebBandOptimizer* optimizer, bool warm,
                          const ClassPath* path) {
    optimizer->SetEdgeConfig(edge_config_);
    optimizer->SetEdgeHook(edge_hook_);
    if (!warm) {
      optimizer->Reset();
      PlanRequest init;
      init.start = request.start;
      init.goal = request.goal;
      init.global_plan =
          path != nullptr ? PathPoses(path->points, request.start, request.goal)
                          : request.global_plan;
      optimizer->Prepare(init);
    }
    optimizer->SetObstacles(obstacles);
    optimizer->SetViaPoints(request.via_points);
    optimizer->SetStartVelocity(request.start_v, request.start_omega);
    optimizer->SetPreferredRotation(0);
  };

  // The band chosen last cycle, warm-started; its poses before this
  // cycle's iterations give its class.
  TebBandOptimizer* warm_optimizer = nullptr;
  std::vector<Eigen::Vector2d> warm_points;
  // A warm band that drives backwards gets a cold rival of its own class
  // (TebConfig::detour_recovery); otherwise its class is never started
  // again.
  bool warm_rival = false;
  int rival_job = -1;
  if (has_current_) {
    TebBandOptimizer* warm = Optimizer(0);
    warm->Prepare(request);
    if (!warm->band().IsEmpty()) {
      warm_points = BandPoints(warm->band());
      warm_optimizer = warm;
      warm_rival = DetourRecoveryDue(config_, warm->band());
    }
  }
  const bool have_warm = warm_optimizer != nullptr;

  // Candidate paths, one per class, around the inflated obstacles (dynamic
  // ones and people at their current positions).  What the classes go
  // around: also the people when they have no terms of their own in the
  // bands, at their current positions or (with SetPeopleAtMeetingPoints)
  // where the robot would meet them.
  const std::vector<Eigen::Vector2d> initial_plan = InitialPlan(request);
  VisibilityGraphOptions graph_options;
  graph_options.inflation =
      config_.footprint.CircumscribedRadius() + config_.min_obstacle_dist;
  graph_options.person_inflation = class_person_inflation_;
  const int max_classes = config_.enable_homotopy_class_planning
                              ? std::max(1, config_.max_number_classes)
                              : 1;
  std::unique_ptr<VisibilityGraph> graph;
  std::vector<ClassPath> paths;
  HSignature initial_signature;

  // Jobs: the warm band (slot 0), then new classes until max_classes bands.
  struct Job {
    int optimizer = 0;
    bool warm = false;
    const ClassPath* path = nullptr;  // nullptr: warm or straight fallback
  };
  std::vector<Job> jobs;
  bool fallback = false;
  // Optimise every band; one optimiser per band, so the solves share
  // nothing but the read-only config, edge config and obstacles.  With
  // screening, every band gets the first selection_screening_iterations
  // outer iterations, and the selection_screening_keep best the rest
  // (below).
  const int outer = config_.no_outer_iterations;
  int screen = outer;
  std::vector<int> progress;
  std::vector<char> failed;
  std::vector<double> screened_cost;

  // Searches the classes and sets up the jobs and their candidates; reads
  // no optimiser, so the warm band can iterate meanwhile.
  auto set_up_jobs = [&] {
    Obstacles class_obstacles = obstacles;
    if (config_.include_dynamic_obstacles && !people_in_bands_) {
      if (meeting_horizon_ > 0.0) {
        AppendPeopleAtMeetingPoints(request, initial_plan, &class_obstacles);
      } else {
        AppendPeopleAsObstacles(request.people, &class_obstacles);
      }
    }
    graph = std::make_unique<VisibilityGraph>(
        class_obstacles, request.start.position(), request.goal.position(),
        graph_options);
    paths = FindClassPaths(*graph, max_classes);
    classes_found_ = static_cast<int>(paths.size());
    initial_signature = ComputeHSignature(initial_plan, graph->charges());
    HSignature warm_signature;
    if (have_warm) {
      warm_signature = ComputeHSignature(warm_points, graph->charges());
      jobs.push_back({0, true, nullptr});
    }
    for (const ClassPath& path : paths) {
      if (static_cast<int>(jobs.size()) >= max_classes) break;
      if (have_warm && path.signature == warm_signature) {
        if (!warm_rival) continue;
        rival_job = static_cast<int>(jobs.size());
        ++detour_rivals_;
      }
      jobs.push_back({static_cast<int>(jobs.size()), false, &path});
    }
    fallback = jobs.empty();
    if (fallback) {
      // No class around the inflated obstacles (e.g. the goal is walled
      // in, or a gap narrower than the inflation): teb's straight line (or
      // the global plan) as the one candidate.
      jobs.push_back({0, false, nullptr});
    }
    if (jobs.size() > 1 && config_.selection_screening_iterations > 0) {
      screen = std::min(config_.selection_screening_iterations, outer);
    }
    // Optimizer(i) may grow optimizers_, so the warm band's iteration
    // holds its optimiser's pointer, not an index into it.
    for (const Job& job : jobs) Optimizer(job.optimizer);
    // One candidate per job, read out when its band has had the screening
    // iterations (or, below, when it failed on the way).
    candidates_.resize(jobs.size());
    for (size_t j = 0; j < jobs.size(); ++j) {
      const Job& job = jobs[j];
      CandidateBand& c = candidates_[j];
      c.optimizer_index = job.optimizer;
      c.warm_start = job.warm;
      c.fallback = fallback;
      if (job.path != nullptr) {
        c.initial_path = job.path->points;
        c.initial_signature = job.path->signature;
      }
    }
    progress.assign(jobs.size(), 0);
    failed.assign(jobs.size(), 0);
    screened_cost.assign(jobs.size(), 0.0);
  };

  // Read out, drop duplicates, select.
  auto read_out = [&](const TebBandOptimizer& optimizer, CandidateBand* c) {
    c->cost = optimizer.SelectionCost();
    c->trajectory = BandTrajectory(optimizer.band());
    c->clearance = BandCheckClearance(optimizer.band(), config_, obstacles);
    if (band_check_) {
      c->clearance = std::min(c->clearance, band_check_(c->trajectory));
    }
    c->collides = !(c->clearance > 0.0);
    c->signature =
        ComputeHSignature(BandPoints(optimizer.band()), graph->charges());
    c->initial_plan_class = c->signature == initial_signature;
  };
  auto screened = [&](size_t j) {
    CandidateBand& c = candidates_[j];
    read_out(*optimizers_[c.optimizer_index], &c);
    screened_cost[j] =
        c.collides ? std::numeric_limits<double>::infinity() : c.cost;
  };
  // One task of the screening (or, without it, of every iteration): band
  // j's outer iteration i, read out at the screening iteration (a band
  // continued beyond it keeps that read-out until it is finished).
  auto step = [&](size_t j, int i) {
    TebBandOptimizer* optimizer = optimizers_[jobs[j].optimizer].get();
    if (i == 0) prepare_band(optimizer, jobs[j].warm, jobs[j].path);
    if (!optimizer->OptimizeIterations(i, i + 1)) return false;
    if (i + 1 == screen) screened(j);
    return true;
  };
  // The candidates as the screening leaves them, and the selection among
  // them: the class in use is the warm band's class after this cycle's
  // solve; returns the selectable candidates, best first.
  auto mark_screened = [&](std::vector<CandidateBand>* c) {
    for (size_t j = 0; j < c->size(); ++j) {
      (*c)[j].outer_iterations = screen;
      (*c)[j].solver_ok = progress[j] >= screen;
    }
  };
  auto select = [&](std::vector<CandidateBand>* c, int* chosen) {
    for (CandidateBand& b : *c) {
      b.current_class = have_warm && b.signature == (*c)[0].signature;
    }
    MarkDuplicateClasses(c);
    *chosen = SelectCandidate(config_, c);
    std::vector<int> order;
    for (size_t i = 0; i < c->size(); ++i) {
      if (Selectable((*c)[i])) order.push_back(static_cast<int>(i));
    }
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      return SelectionKey((*c)[a]) < SelectionKey((*c)[b]);
    });
    return order;
  };
  auto keep = [&](const std::vector<int>& order) {
    return std::min(order.size(),
                    static_cast<size_t>(config_.selection_screening_keep));
  };
  // What an idle thread does in the screening (under its lock).  While the
  // last bands are screened: continue the screened band of lowest screened
  // cost (it is nearly always among those kept).  Once all are: continue the
  // bands the screening keeps (as select will find them below, on the same
  // read-outs), least advanced first, so that their remaining iterations start
  // without waiting for the others'. The choice only decides what runs when;
  // each band's result is the same.
  std::vector<int> kept;
  bool kept_known = false;
  auto idle = [&](const std::vector<char>& busy) {
    bool all_screened = true;
    for (size_t j = 0; j < jobs.size(); ++j) {
      if (!failed[j] && progress[j] < screen) all_screened = false;
    }
    int best = -1;
    if (!all_screened) {
      for (size_t j = 0; j < jobs.size(); ++j) {
        if (progress[j] < screen || progress[j] >= outer || failed[j] ||
            busy[j] || !std::isfinite(screened_cost[j])) {
          continue;
        }
        if (best < 0 || screened_cost[j] < screened_cost[best]) {
          best = static_cast<int>(j);
        }
      }
      return best;
    }
    if (!kept_known) {
      std::vector<CandidateBand> c = candidates_;
      mark_screened(&c);
      int chosen = -1;
      kept = select(&c, &chosen);
      kept.resize(keep(kept));
      kept_known = true;
    }
    for (int b : kept) {
      if (busy[b] || failed[b] || progress[b] >= outer) continue;
      if (best < 0 || progress[b] < progress[best]) best = b;
    }
    return best;
  };
  auto make_screening = [&](int running) {
    return std::make_unique<OuterIterations>(
        std::vector<int>(jobs.size(), screen), step, &progress, &failed,
        screen < outer ? OuterIterations::Idle(idle) : nullptr, running);
  };

  if (have_warm && num_threads_ > 1) {
    // The warm band's first iteration needs nothing from the class search:
    // it starts on a second thread while this one searches, and goes on
    // with the screening when both are done.  If no thread has taken it up
    // by the end of the search, it is queued as usual.
    enum class Warm { kPending, kClaimed, kRunning, kDone };
    std::mutex mutex;  // guards warm and screening's creation
    Warm warm = Warm::kPending;
    bool warm_ok = false;
    std::unique_ptr<OuterIterations> screening;
    // The warm band's first iteration as step(0, 0) would end it, counted
    // in `screening`, which holds band 0 as running.
    auto count_warm = [&](bool ok) {
      if (ok && screen == 1) screened(0);
      screening->Ran(0, 0, ok);
    };
    auto warm_ahead = [&] {
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (warm != Warm::kPending) return;
        warm = Warm::kRunning;
      }
      prepare_band(warm_optimizer, /*warm=*/true, nullptr);
      const bool ok = warm_optimizer->OptimizeIterations(0, 1);
      std::unique_lock<std::mutex> lock(mutex);
      warm = Warm::kDone;
      warm_ok = ok;
      if (screening == nullptr) return;  // the search counts it
      lock.unlock();
      count_warm(ok);
      screening->Work();
    };
    arena_->Execute([&] {
      tbb::task_group group;
      group.run(warm_ahead);
      if (class_search_hook_) class_search_hook_();
      set_up_jobs();
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (warm == Warm::kPending) warm = Warm::kClaimed;
        warm_ran_ahead_ = warm != Warm::kClaimed;
        screening = make_screening(warm == Warm::kClaimed ? -1 : 0);
        // Finished before the queue existed: counted here.
        if (warm == Warm::kDone) count_warm(warm_ok);
      }
      // Threads beyond the two, as RunOuterIterations would use them.
      const int workers = std::min(num_threads_, static_cast<int>(jobs.size()));
      for (int w = 2; w < workers; ++w) {
        group.run([&] { screening->Work(); });
      }
      screening->Work();
      group.wait();
    });
  } else {
    set_up_jobs();
    RunOuterIterations(make_screening(-1).get(), arena_.get());
  }
  mark_screened(&candidates_);
  for (CandidateBand& c : candidates_) {
    // Failed within the screening iterations: the band as it was left.
    if (!c.solver_ok) read_out(*optimizers_[c.optimizer_index], &c);
  }
  // Finishes screened bands: the remaining outer iterations (from where the
  // screening left each), interleaved on the threads.
  auto finish = [&](const std::vector<int>& which) {
    const std::vector<int> before = progress;
    std::vector<int> last = progress;  // no iterations for the others
    for (int b : which) last[b] = outer;
    OuterIterations finishing(
        last,
        [&](size_t j, int i) {
          CandidateBand& c = candidates_[j];
          if (!optimizers_[c.optimizer_index]->OptimizeIterations(i, i + 1)) {
            return false;
          }
          // Read out on the band's thread, while others may still run.
          if (i + 1 == outer) read_out(*optimizers_[c.optimizer_index], &c);
          return true;
        },
        &progress, &failed);
    RunOuterIterations(&finishing, arena_.get());
    for (int b : which) {
      CandidateBand& c = candidates_[b];
      c.solver_ok = !failed[b] && progress[b] == outer;
      c.outer_iterations = outer;
      c.screened_out = false;
      // Read out here: a band that failed on the way (as it was left), and
      // one the screening had already taken to the end.
      if (!c.solver_ok || before[b] >= outer) {
        read_out(*optimizers_[c.optimizer_index], &c);
      }
    }
  };
  const std::vector<int> order = select(&candidates_, &chosen_);
  if (screen < outer) {
    // Screened: the selection_screening_keep best by the screened selection
    // costs are finished and selected among; if all of them collide, the
    // next best one, until one does not or none is left.
    for (CandidateBand& c : candidates_) c.screened_out = true;
    const size_t kept_count = keep(order);
    std::vector<int> finished(order.begin(), order.begin() + kept_count);
    if (rival_job >= 0) {
      // The detour rival starts cold, so after the screening iterations it
      // is far from its optimum, and as a band of the warm band's class one
      // of the two would be dropped there as a duplicate: the rival never
      // won (traced in turn_right, seed 108: 128-150 against 14 for a warm
      // band of 14 s for 5 m), or won unfinished.  Both are finished and
      // compared on their finished costs.
      for (const int j : {0, rival_job}) {
        if (std::find(finished.begin(), finished.end(), j) == finished.end()) {
          finished.push_back(j);
        }
      }
    }
    finish(finished);
    MarkDuplicateClasses(&candidates_);
    chosen_ = SelectCandidate(config_, &candidates_);
    for (size_t next = kept_count; chosen_ < 0 && next < order.size(); ++next) {
      finish({order[next]});
      MarkDuplicateClasses(&candidates_);
      chosen_ = SelectCandidate(config_, &candidates_);
    }
  }
  if (chosen_ < 0) {
    // Nothing usable: report the cheapest band that the solver finished (it
    // collides, so the status says infeasible), else the first.
    double best = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < candidates_.size(); ++i) {
      if (candidates_[i].solver_ok && candidates_[i].cost < best) {
        best = candidates_[i].cost;
        chosen_ = static_cast<int>(i);
      }
    }
    if (chosen_ < 0) chosen_ = 0;
    candidates_[chosen_].chosen = true;
    if (candidates_[chosen_].outer_iterations < outer) finish({chosen_});
  }
  for (size_t j = 0; j < candidates_.size(); ++j) {
    candidates_[j].iterations_run = progress[j] + (failed[j] ? 1 : 0);
  }
  if (rival_job >= 0 && chosen_ == rival_job) ++detour_switches_;
  const CandidateBand& chosen = candidates_[chosen_];
  const TebBandOptimizer& optimizer = *optimizers_[chosen.optimizer_index];

  if (!chosen.solver_ok) {
    result.status = PlanStatus::kFailed;
    result.reason = "solver failed: " + optimizer.last_result().message;
    result.trajectory = chosen.trajectory;
  } else {
    FinishBandResult(optimizer.band(), config_, obstacles, &result);
    if (result.status == PlanStatus::kOk && chosen.collides) {
      // Clear of the obstacles, so it is the caller's band check that fails.
      result.status = PlanStatus::kInfeasible;
      result.reason = band_check_reason_;
      result.v = 0.0;
      result.omega = 0.0;
    }
  }
  if (fallback) {
    const std::string why =
        "no homotopy class around the obstacles inflated by " +
        std::to_string(graph_options.inflation) +
        " m; used the straight-line band";
    result.reason = result.reason.empty() ? why : why + "; " + result.reason;
  }
  for (const auto& [name, cost] : optimizer.last_result().cost_per_edge_type) {
    result.cost_per_edge_type[name] = cost.cost;
    result.edges_per_type[name] = cost.count;
  }
  result.total_cost = optimizer.total_cost();

  // Keep the chosen band warm in slot 0 for the next cycle.
  if (chosen.solver_ok) {
    const int from = chosen.optimizer_index;
    if (from != 0) {
      std::swap(optimizers_[0], optimizers_[from]);
      for (CandidateBand& c : candidates_) {
        if (c.optimizer_index == 0) {
          c.optimizer_index = from;
        } else if (c.optimizer_index == from) {
          c.optimizer_index = 0;
        }
      }
    }
    chosen_optimizer_ = 0;
    has_current_ = true;
  } else {
    chosen_optimizer_ = chosen.optimizer_index;
    has_current_ = false;
  }
  // A warm band frozen in a local minimum survives new classes of the same
  // signature (they are skipped): drop it when the robot stalls.
  if (stall_.Update(config_, request, result.status)) has_current_ = false;
  finish_time();
  return result;
}

}  // namespace mpteb
