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

std::vector<int> SelectionOrder(const TebConfig& config, bool have_warm,
                                std::vector<CandidateBand>* candidates,
                                int* chosen) {
  CHECK(candidates != nullptr);
  CHECK(chosen != nullptr);
  std::vector<CandidateBand>& c = *candidates;
  for (CandidateBand& b : c) {
    b.current_class = have_warm && b.signature == c[0].signature;
  }
  MarkDuplicateClasses(candidates);
  *chosen = SelectCandidate(config, candidates);
  std::vector<int> order;
  for (size_t i = 0; i < c.size(); ++i) {
    if (Selectable(c[i])) order.push_back(static_cast<int>(i));
  }
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return SelectionKey(c[a]) < SelectionKey(c[b]);
  });
  return order;
}

// One planning cycle of HomotopyTebPlanner::Plan: its steps, in the order
// Run() takes them, and the state they share.  It lives for one call and
// works on the planner's optimisers and candidates.
class HomotopyTebPlanner::Cycle {
 public:
  Cycle(HomotopyTebPlanner* planner, const PlanRequest& request)
      : planner_(*planner),
        request_(request),
        config_(planner->config_),
        candidates_(planner->candidates_),
        outer_(config_.no_outer_iterations),
        screen_(outer_) {}

  PlanResult Run() {
    obstacles_ = request_.obstacles;
    if (config_.include_dynamic_obstacles && planner_.people_in_bands_) {
      AppendPeopleAsObstacles(request_.people, &obstacles_);
    }
    TakeWarmBand();
    Screen();
    SelectAndFinish();
    PlanResult result = Report();
    KeepChosenWarm(result.status);
    return result;
  }

 private:
  // A job: one band of this cycle, in the optimiser `optimizer`.
  struct Job {
    int optimizer = 0;
    bool warm = false;
    const ClassPath* path = nullptr;  // nullptr: warm or straight fallback
  };

  // Step 1: the band chosen last cycle, warm-started (teb's updateAndPrune);
  // its poses before this cycle's iterations give its class.  A warm band
  // that drives backwards gets a cold rival of its own class
  // (TebConfig::detour_recovery); otherwise its class is never started
  // again.
  void TakeWarmBand() {
    if (!planner_.has_current_) return;
    TebBandOptimizer* warm = planner_.Optimizer(0);
    warm->Prepare(request_);
    if (warm->band().IsEmpty()) return;
    warm_points_ = BandPoints(warm->band());
    warm_optimizer_ = warm;
    warm_rival_ = DetourRecoveryDue(config_, warm->band());
  }
  bool have_warm() const { return warm_optimizer_ != nullptr; }

  // Step 2: candidate paths, one per class, around the inflated obstacles
  // (dynamic ones and people at their current positions), and the jobs
  // and candidates: the warm band (slot 0), then new classes until
  // max_classes bands.  What the classes go around: also the people when
  // they have no terms of their own in the bands, at their current
  // positions or (with SetPeopleAtMeetingPoints) where the robot would meet
  // them.  Reads no optimiser, so the warm band can iterate meanwhile.
  void SearchClasses() {
    initial_plan_ = InitialPlan(request_);
    graph_options_.inflation =
        config_.footprint.CircumscribedRadius() + config_.min_obstacle_dist;
    graph_options_.person_inflation = planner_.class_person_inflation_;
    const int max_classes = config_.enable_homotopy_class_planning
                                ? std::max(1, config_.max_number_classes)
                                : 1;
    Obstacles class_obstacles = obstacles_;
    if (config_.include_dynamic_obstacles && !planner_.people_in_bands_) {
      if (planner_.meeting_horizon_ > 0.0) {
        planner_.AppendPeopleAtMeetingPoints(request_, initial_plan_,
                                             &class_obstacles);
      } else {
        AppendPeopleAsObstacles(request_.people, &class_obstacles);
      }
    }
    graph_ = std::make_unique<VisibilityGraph>(
        class_obstacles, request_.start.position(), request_.goal.position(),
        graph_options_);
    paths_ = FindClassPaths(*graph_, max_classes);
    planner_.classes_found_ = static_cast<int>(paths_.size());
    initial_signature_ = ComputeHSignature(initial_plan_, graph_->charges());
    HSignature warm_signature;
    if (have_warm()) {
      warm_signature = ComputeHSignature(warm_points_, graph_->charges());
      jobs_.push_back({0, true, nullptr});
    }
    for (const ClassPath& path : paths_) {
      if (static_cast<int>(jobs_.size()) >= max_classes) break;
      if (have_warm() && path.signature == warm_signature) {
        if (!warm_rival_) continue;
        rival_job_ = static_cast<int>(jobs_.size());
        ++planner_.detour_rivals_;
      }
      jobs_.push_back({static_cast<int>(jobs_.size()), false, &path});
    }
    fallback_ = jobs_.empty();
    if (fallback_) {
      // No class around the inflated obstacles (e.g. the goal is walled
      // in, or a gap narrower than the inflation): teb's straight line (or
      // the global plan) as the one candidate.
      jobs_.push_back({0, false, nullptr});
    }
    // With screening, every band gets the first
    // selection_screening_iterations outer iterations, and the
    // selection_screening_keep best the rest (SelectAndFinish).
    if (jobs_.size() > 1 && config_.selection_screening_iterations > 0) {
      screen_ = std::min(config_.selection_screening_iterations, outer_);
    }
    // Optimizer(i) may grow optimizers_, so the warm band's iteration
    // holds its optimiser's pointer, not an index into it.
    for (const Job& job : jobs_) planner_.Optimizer(job.optimizer);
    // One candidate per job, read out when its band has had the screening
    // iterations (or, below, when it failed on the way).
    candidates_.resize(jobs_.size());
    for (size_t j = 0; j < jobs_.size(); ++j) {
      const Job& job = jobs_[j];
      CandidateBand& c = candidates_[j];
      c.optimizer_index = job.optimizer;
      c.warm_start = job.warm;
      c.fallback = fallback_;
      if (job.path != nullptr) {
        c.initial_path = job.path->points;
        c.initial_signature = job.path->signature;
      }
    }
    progress_.assign(jobs_.size(), 0);
    failed_.assign(jobs_.size(), 0);
    screened_cost_.assign(jobs_.size(), 0.0);
  }

  // Step 3: the screening iterations of every band; one optimiser per band,
  // so the solves share nothing but the read-only config, edge config and
  // obstacles.
  void Screen() {
    if (have_warm() && planner_.num_threads_ > 1) {
      ScreenWithWarmAhead();
    } else {
      SearchClasses();
      RunOuterIterations(MakeScreening(-1).get(), planner_.arena_.get());
    }
    MarkScreened(&candidates_);
    for (CandidateBand& c : candidates_) {
      // Failed within the screening iterations: the band as it was left.
      if (!c.solver_ok) ReadOut(Optimizer(c), &c);
    }
  }

  // The class search of step 2 and the screening, with the warm band's
  // first iteration, which needs nothing from the search, started on a
  // second thread while this one searches; it goes on with the screening
  // when both are done.  If no thread has taken it up by the end of the
  // search, it is queued as usual.
  void ScreenWithWarmAhead() {
    enum class Warm { kPending, kClaimed, kRunning, kDone };
    std::mutex mutex;  // guards warm and screening's creation
    Warm warm = Warm::kPending;
    bool warm_ok = false;
    std::unique_ptr<OuterIterations> screening;
    // The warm band's first iteration as Step(0, 0) would end it, counted
    // in `screening`, which holds band 0 as running.
    auto count_warm = [&](bool ok) {
      if (ok && screen_ == 1) Screened(0);
      screening->Ran(0, 0, ok);
    };
    auto warm_ahead = [&] {
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (warm != Warm::kPending) return;
        warm = Warm::kRunning;
      }
      PrepareBand(warm_optimizer_, /*warm=*/true, nullptr);
      const bool ok = warm_optimizer_->OptimizeIterations(0, 1);
      std::unique_lock<std::mutex> lock(mutex);
      warm = Warm::kDone;
      warm_ok = ok;
      if (screening == nullptr) return;  // the search counts it
      lock.unlock();
      count_warm(ok);
      screening->Work();
    };
    planner_.arena_->Execute([&] {
      tbb::task_group group;
      group.run(warm_ahead);
      if (planner_.class_search_hook_) planner_.class_search_hook_();
      SearchClasses();
      bool warm_thread_joins = false;
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (warm == Warm::kPending) warm = Warm::kClaimed;
        planner_.warm_ran_ahead_ = warm != Warm::kClaimed;
        screening = MakeScreening(warm == Warm::kClaimed ? -1 : 0);
        // Finished before the queue existed: counted here.
        if (warm == Warm::kDone) count_warm(warm_ok);
        warm_thread_joins = warm == Warm::kRunning;
      }
      // The other threads, as RunOuterIterations would use them.  Only a
      // warm band still running joins the screening when it is done; one
      // that finished during the search (or never started) has left its
      // thread, which gets a worker of its own: else a search slower than
      // the warm band's iteration (20 people: 1.1 ms against 0.9) left the
      // whole screening to this thread.
      const int workers =
          std::min(planner_.num_threads_, static_cast<int>(jobs_.size()));
      for (int w = warm_thread_joins ? 2 : 1; w < workers; ++w) {
        group.run([&] { screening->Work(); });
      }
      screening->Work();
      group.wait();
    });
  }

  // Step 4: selection.  Screened: the selection_screening_keep best by the
  // screened selection costs are finished and selected among; if all of
  // them collide, the next best one, until one does not or none is left.
  // Nothing usable: the cheapest band that the solver finished (it
  // collides, so the status says infeasible), else the first.
  void SelectAndFinish() {
    int& chosen = planner_.chosen_;
    const std::vector<int> order =
        SelectionOrder(config_, have_warm(), &candidates_, &chosen);
    if (screen_ < outer_) {
      for (CandidateBand& c : candidates_) c.screened_out = true;
      const size_t kept_count = Keep(order);
      Finish(BandsToFinish(order));
      MarkDuplicateClasses(&candidates_);
      chosen = SelectCandidate(config_, &candidates_);
      for (size_t next = kept_count; chosen < 0 && next < order.size();
           ++next) {
        Finish({order[next]});
        MarkDuplicateClasses(&candidates_);
        chosen = SelectCandidate(config_, &candidates_);
      }
    }
    if (chosen < 0) {
      double best = std::numeric_limits<double>::infinity();
      for (size_t i = 0; i < candidates_.size(); ++i) {
        if (candidates_[i].solver_ok && candidates_[i].cost < best) {
          best = candidates_[i].cost;
          chosen = static_cast<int>(i);
        }
      }
      if (chosen < 0) chosen = 0;
      candidates_[chosen].chosen = true;
      if (candidates_[chosen].outer_iterations < outer_) Finish({chosen});
    }
    for (size_t j = 0; j < candidates_.size(); ++j) {
      candidates_[j].iterations_run = progress_[j] + (failed_[j] ? 1 : 0);
    }
    if (rival_job_ >= 0 && chosen == rival_job_) ++planner_.detour_switches_;
  }

  // Step 5: the result follows the chosen band.
  PlanResult Report() const {
    PlanResult result;
    const CandidateBand& chosen = candidates_[planner_.chosen_];
    const TebBandOptimizer& optimizer = Optimizer(chosen);
    if (!chosen.solver_ok) {
      result.status = PlanStatus::kFailed;
      result.reason = "solver failed: " + optimizer.last_result().message;
      result.trajectory = chosen.trajectory;
    } else {
      FinishBandResult(optimizer.band(), config_, obstacles_, &result);
      if (result.status == PlanStatus::kOk && chosen.collides) {
        // Clear of the obstacles, so it is the caller's band check that
        // fails.
        result.status = PlanStatus::kInfeasible;
        result.reason = planner_.band_check_reason_;
        result.v = 0.0;
        result.omega = 0.0;
      }
    }
    if (fallback_) {
      const std::string why =
          "no homotopy class around the obstacles inflated by " +
          std::to_string(graph_options_.inflation) +
          " m; used the straight-line band";
      result.reason = result.reason.empty() ? why : why + "; " + result.reason;
    }
    for (const auto& [name, cost] :
         optimizer.last_result().cost_per_edge_type) {
      result.cost_per_edge_type[name] = cost.cost;
      result.edges_per_type[name] = cost.count;
    }
    result.total_cost = optimizer.total_cost();
    return result;
  }

  // Step 6: the chosen band stays warm in slot 0 for the next cycle.  A
  // warm band frozen in a local minimum survives new classes of the same
  // signature (they are skipped): it is dropped when the robot stalls.
  void KeepChosenWarm(PlanStatus status) {
    const CandidateBand& chosen = candidates_[planner_.chosen_];
    if (chosen.solver_ok) {
      const int from = chosen.optimizer_index;
      if (from != 0) {
        std::swap(planner_.optimizers_[0], planner_.optimizers_[from]);
        for (CandidateBand& c : candidates_) {
          if (c.optimizer_index == 0) {
            c.optimizer_index = from;
          } else if (c.optimizer_index == from) {
            c.optimizer_index = 0;
          }
        }
      }
      planner_.chosen_optimizer_ = 0;
      planner_.has_current_ = true;
    } else {
      planner_.chosen_optimizer_ = chosen.optimizer_index;
      planner_.has_current_ = false;
    }
    if (planner_.stall_.Update(config_, request_, status)) {
      planner_.has_current_ = false;
    }
  }

  TebBandOptimizer& Optimizer(const CandidateBand& c) const {
    return *planner_.optimizers_[c.optimizer_index];
  }

  // How a band is set up for this cycle's first outer iteration: a warm
  // one keeps its poses (Prepare in TakeWarmBand), a new one starts from
  // `path` (or the straight line).
  void PrepareBand(TebBandOptimizer* optimizer, bool warm,
                   const ClassPath* path) const {
    optimizer->SetEdgeConfig(planner_.edge_config_);
    optimizer->SetEdgeHook(planner_.edge_hook_);
    if (!warm) {
      optimizer->Reset();
      PlanRequest init;
      init.start = request_.start;
      init.goal = request_.goal;
      init.global_plan =
          path != nullptr
              ? PathPoses(path->points, request_.start, request_.goal)
              : request_.global_plan;
      optimizer->Prepare(init);
    }
    optimizer->SetObstacles(obstacles_);
    optimizer->SetViaPoints(request_.via_points);
    optimizer->SetStartVelocity(request_.start_v, request_.start_omega);
    optimizer->SetPreferredRotation(0);
  }

  // A candidate's cost, trajectory, clearance and class, read off its band.
  void ReadOut(const TebBandOptimizer& optimizer, CandidateBand* c) const {
    c->cost = optimizer.SelectionCost();
    c->trajectory = BandTrajectory(optimizer.band());
    c->clearance = BandCheckClearance(optimizer.band(), config_, obstacles_);
    if (planner_.band_check_) {
      c->clearance =
          std::min(c->clearance, planner_.band_check_(c->trajectory));
    }
    c->collides = !(c->clearance > 0.0);
    c->signature =
        ComputeHSignature(BandPoints(optimizer.band()), graph_->charges());
    c->initial_plan_class = c->signature == initial_signature_;
  }

  void Screened(size_t j) {
    CandidateBand& c = candidates_[j];
    ReadOut(Optimizer(c), &c);
    screened_cost_[j] =
        c.collides ? std::numeric_limits<double>::infinity() : c.cost;
  }

  // One task of the screening (or, without it, of every iteration): band
  // j's outer iteration i, read out at the screening iteration (a band
  // continued beyond it keeps that read-out until it is finished).
  bool Step(size_t j, int i) {
    TebBandOptimizer* optimizer =
        planner_.optimizers_[jobs_[j].optimizer].get();
    if (i == 0) PrepareBand(optimizer, jobs_[j].warm, jobs_[j].path);
    if (!optimizer->OptimizeIterations(i, i + 1)) return false;
    if (i + 1 == screen_) Screened(j);
    return true;
  }

  // The candidates as the screening leaves them.
  void MarkScreened(std::vector<CandidateBand>* c) const {
    for (size_t j = 0; j < c->size(); ++j) {
      (*c)[j].outer_iterations = screen_;
      (*c)[j].solver_ok = progress_[j] >= screen_;
    }
  }

  size_t Keep(const std::vector<int>& order) const {
    return std::min(order.size(),
                    static_cast<size_t>(config_.selection_screening_keep));
  }

  // The bands finished after the screening: the Keep(order) first of the
  // selection order, and the warm band and its detour rival when there is
  // one.  The rival starts cold, so after the screening iterations it is
  // far from its optimum, and as a band of the warm band's class one of
  // the two would be dropped there as a duplicate: the rival never won
  // (traced in turn_right, seed 108: 128-150 against 14 for a warm band of
  // 14 s for 5 m), or won unfinished.  Both are finished and compared on
  // their finished costs.
  std::vector<int> BandsToFinish(const std::vector<int>& order) const {
    std::vector<int> finished(order.begin(), order.begin() + Keep(order));
    if (rival_job_ >= 0) {
      for (const int j : {0, rival_job_}) {
        if (std::find(finished.begin(), finished.end(), j) == finished.end()) {
          finished.push_back(j);
        }
      }
    }
    return finished;
  }

  // What an idle thread does in the screening (under its lock).  While the
  // last bands are screened: continue the screened band of lowest screened
  // cost (it is nearly always among those kept).  Once all are: continue
  // the bands SelectAndFinish will finish (BandsToFinish, on the same
  // read-outs; with a detour rival also it and the warm band, else the
  // rival's remaining iterations ran alone on one thread after the
  // screening), least advanced first, so that their remaining iterations
  // start without waiting for the others'.  The choice only decides what
  // runs when; each band's result is the same.
  int Idle(const std::vector<char>& busy) {
    bool all_screened = true;
    for (size_t j = 0; j < jobs_.size(); ++j) {
      if (!failed_[j] && progress_[j] < screen_) all_screened = false;
    }
    int best = -1;
    if (!all_screened) {
      for (size_t j = 0; j < jobs_.size(); ++j) {
        if (progress_[j] < screen_ || progress_[j] >= outer_ || failed_[j] ||
            busy[j] || !std::isfinite(screened_cost_[j])) {
          continue;
        }
        if (best < 0 || screened_cost_[j] < screened_cost_[best]) {
          best = static_cast<int>(j);
        }
      }
      return best;
    }
    if (!kept_known_) {
      std::vector<CandidateBand> c = candidates_;
      MarkScreened(&c);
      int chosen = -1;
      kept_ = BandsToFinish(SelectionOrder(config_, have_warm(), &c, &chosen));
      kept_known_ = true;
    }
    for (int b : kept_) {
      if (busy[b] || failed_[b] || progress_[b] >= outer_) continue;
      if (best < 0 || progress_[b] < progress_[best]) best = b;
    }
    return best;
  }

  std::unique_ptr<OuterIterations> MakeScreening(int running) {
    return std::make_unique<OuterIterations>(
        std::vector<int>(jobs_.size(), screen_),
        [this](size_t j, int i) { return Step(j, i); }, &progress_, &failed_,
        screen_ < outer_
            ? OuterIterations::Idle(
                  [this](const std::vector<char>& busy) { return Idle(busy); })
            : nullptr,
        running);
  }

  // Finishes screened bands: the remaining outer iterations (from where
  // the screening left each), interleaved on the threads.
  void Finish(const std::vector<int>& which) {
    const std::vector<int> before = progress_;
    std::vector<int> last = progress_;  // no iterations for the others
    for (int b : which) last[b] = outer_;
    OuterIterations finishing(
        last,
        [&](size_t j, int i) {
          CandidateBand& c = candidates_[j];
          if (!Optimizer(c).OptimizeIterations(i, i + 1)) return false;
          // Read out on the band's thread, while others may still run.
          if (i + 1 == outer_) ReadOut(Optimizer(c), &c);
          return true;
        },
        &progress_, &failed_);
    RunOuterIterations(&finishing, planner_.arena_.get());
    for (int b : which) {
      CandidateBand& c = candidates_[b];
      c.solver_ok = !failed_[b] && progress_[b] == outer_;
      c.outer_iterations = outer_;
      c.screened_out = false;
      // Read out here: a band that failed on the way (as it was left), and
      // one the screening had already taken to the end.
      if (!c.solver_ok || before[b] >= outer_) ReadOut(Optimizer(c), &c);
    }
  }

  HomotopyTebPlanner& planner_;
  const PlanRequest& request_;
  const TebConfig& config_;
  std::vector<CandidateBand>& candidates_;  // the planner's
  const int outer_;                         // no_outer_iterations
  int screen_;  // outer iterations every band gets before selection

  Obstacles obstacles_;  // of the bands
  TebBandOptimizer* warm_optimizer_ = nullptr;
  std::vector<Eigen::Vector2d> warm_points_;
  bool warm_rival_ = false;
  int rival_job_ = -1;

  std::vector<Eigen::Vector2d> initial_plan_;
  VisibilityGraphOptions graph_options_;
  std::unique_ptr<VisibilityGraph> graph_;
  std::vector<ClassPath> paths_;  // jobs_ point into it
  HSignature initial_signature_;
  std::vector<Job> jobs_;
  bool fallback_ = false;

  // Per job: outer iterations done, failed, cost after the screening.
  std::vector<int> progress_;
  std::vector<char> failed_;
  std::vector<double> screened_cost_;
  // The bands to finish (BandsToFinish), once every band is screened (Idle).
  std::vector<int> kept_;
  bool kept_known_ = false;
};

PlanResult HomotopyTebPlanner::Plan(const PlanRequest& request) {
  const auto start_time = std::chrono::steady_clock::now();
  candidates_.clear();
  chosen_ = -1;
  chosen_optimizer_ = -1;
  classes_found_ = 0;
  warm_ran_ahead_ = false;
  PlanResult result;
  if (!CheckGoal(request, config_, &result)) {
    result = Cycle(this, request).Run();
  }
  result.solve_ms = std::chrono::duration<double, std::milli>(
                        std::chrono::steady_clock::now() - start_time)
                        .count();
  return result;
}

}  // namespace mpteb
