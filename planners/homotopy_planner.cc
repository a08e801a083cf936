#include "planners/homotopy_planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <functional>
#include <limits>
#include <mutex>
#include <utility>

#include "glog/logging.h"
#include "oneapi/tbb/parallel_for.h"
#include "oneapi/tbb/task_arena.h"
#include "planners/band_checks.h"
#include "planners/initial_path.h"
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

// Runs outer iterations [first[j], last[j]) of every band j, calling
// step(j, i) for iteration i, on up to num_threads threads.  One task is one
// outer iteration, taken first-in first-out and its successor queued at the
// back, so the bands interleave: 5 bands of 4 iterations on 2 threads take
// 10 iteration times, where one task per band takes 12 (3 bands on one
// thread).  A band stops at its first failed step.  Each band's iterations
// run in order, so the result is the same on any number of threads.
void RunOuterIterations(const std::vector<int>& first,
                        const std::vector<int>& last, int num_threads,
                        const std::function<bool(size_t, int)>& step) {
  CHECK_EQ(first.size(), last.size());
  std::deque<std::pair<size_t, int>> queue;
  for (size_t j = 0; j < first.size(); ++j) {
    if (first[j] < last[j]) queue.emplace_back(j, first[j]);
  }
  if (num_threads <= 1 || queue.size() <= 1) {
    while (!queue.empty()) {
      const auto [j, i] = queue.front();
      queue.pop_front();
      if (step(j, i) && i + 1 < last[j]) queue.emplace_back(j, i + 1);
    }
    return;
  }
  std::mutex mutex;
  // A worker leaves when the queue is empty: every band left is then
  // running on another worker, which queues its successor itself.
  auto worker = [&](int) {
    for (;;) {
      std::pair<size_t, int> task;
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (queue.empty()) return;
        task = queue.front();
        queue.pop_front();
      }
      const auto [j, i] = task;
      if (step(j, i) && i + 1 < last[j]) {
        std::lock_guard<std::mutex> lock(mutex);
        queue.emplace_back(j, i + 1);
      }
    }
  };
  const int workers = std::min(num_threads, static_cast<int>(first.size()));
  tbb::task_arena arena(workers);
  arena.execute([&] { tbb::parallel_for(0, workers, worker); });
}

// The screening iterations [0, screen) of every band, as
// RunOuterIterations, and, while the last screening iterations run, a
// worker that would idle continues the band with the lowest screened cost
// so far beyond `screen` (towards `outer`): that band is nearly always among
// the ones finished afterwards, so the work is not lost, and the wait for
// the last screened band is used.  Which band gets such iterations depends
// on timing, but every band's iterations run in order, so a band finished
// later is the same band, and screened results are read out (on_screened)
// when a band reaches `screen`, before any further iteration.  progress[j]
// returns the iterations band j got; failed[j] whether one failed.
void RunScreening(int bands, int screen, int outer, int num_threads,
                  const std::function<bool(size_t, int)>& step,
                  const std::function<double(size_t)>& on_screened,
                  std::vector<int>* progress, std::vector<char>* failed) {
  progress->assign(bands, 0);
  failed->assign(bands, 0);
  std::vector<double> cost(bands, 0.0);
  std::vector<char> running(bands, 0);
  std::deque<std::pair<size_t, int>> queue;
  for (int j = 0; j < bands; ++j) {
    if (screen > 0) queue.emplace_back(j, 0);
  }
  int screening = screen > 0 ? bands : 0;  // bands not yet screened
  std::mutex mutex;
  const bool speculate = num_threads > 1 && screen < outer;
  auto worker = [&](int) {
    std::unique_lock<std::mutex> lock(mutex);
    for (;;) {
      std::pair<size_t, int> task;
      if (!queue.empty()) {
        task = queue.front();
        queue.pop_front();
      } else if (speculate && screening > 0) {
        int best = -1;
        for (int j = 0; j < bands; ++j) {
          if ((*progress)[j] < screen || (*progress)[j] >= outer ||
              (*failed)[j] || running[j] || !std::isfinite(cost[j])) {
            continue;
          }
          if (best < 0 || cost[j] < cost[best]) best = j;
        }
        if (best < 0) return;
        task = {static_cast<size_t>(best), (*progress)[best]};
      } else {
        return;
      }
      const auto [j, i] = task;
      running[j] = 1;
      lock.unlock();
      const bool ok = step(j, i);
      const bool screened_now = ok && i + 1 == screen;
      const double screened = screened_now ? on_screened(j) : 0.0;
      lock.lock();
      running[j] = 0;
      if (ok) {
        (*progress)[j] = i + 1;
      } else {
        (*failed)[j] = 1;
      }
      if (screened_now) cost[j] = screened;
      if (i < screen && (i + 1 == screen || !ok)) --screening;
      if (ok && i + 1 < screen) queue.emplace_back(j, i + 1);
    }
  };
  if (num_threads <= 1 || bands <= 1) {
    worker(0);
    return;
  }
  const int workers = std::min(num_threads, bands);
  tbb::task_arena arena(workers);
  arena.execute([&] { tbb::parallel_for(0, workers, worker); });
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
    if (!c.solver_ok || c.collides || c.duplicate || c.screened_out) continue;
    const double cost = std::isfinite(c.selection_cost)
                            ? c.selection_cost
                            : std::numeric_limits<double>::infinity();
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
}

HomotopyTebPlanner::~HomotopyTebPlanner() = default;

void HomotopyTebPlanner::Reset() {
  for (auto& optimizer : optimizers_) optimizer->Reset();
  has_current_ = false;
  candidates_.clear();
  chosen_ = -1;
  chosen_optimizer_ = -1;
  classes_found_ = 0;
  stall_.Clear();
}

void HomotopyTebPlanner::SetEdgeHook(TebBandOptimizer::EdgeHook hook) {
  edge_hook_ = std::move(hook);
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

PlanResult HomotopyTebPlanner::Plan(const PlanRequest& request) {
  const auto start_time = std::chrono::steady_clock::now();
  PlanResult result;
  candidates_.clear();
  chosen_ = -1;
  chosen_optimizer_ = -1;
  classes_found_ = 0;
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
  // What the classes go around: also the people (at their current
  // positions) when they have no terms of their own in the bands.
  Obstacles class_obstacles = obstacles;
  if (config_.include_dynamic_obstacles && !people_in_bands_) {
    AppendPeopleAsObstacles(request.people, &class_obstacles);
  }

  // Candidate paths, one per class, around the inflated obstacles (dynamic
  // ones and people at their current positions).
  VisibilityGraphOptions graph_options;
  graph_options.inflation =
      config_.footprint.CircumscribedRadius() + config_.min_obstacle_dist;
  const VisibilityGraph graph(class_obstacles, request.start.position(),
                              request.goal.position(), graph_options);
  const std::vector<Eigen::Vector2d>& charges = graph.charges();
  const int max_classes =
      config_.enable_homotopy_class_planning
          ? std::max(1, config_.max_number_classes)
          : 1;
  const std::vector<ClassPath> paths = FindClassPaths(graph, max_classes);
  classes_found_ = static_cast<int>(paths.size());
  const HSignature initial_signature =
      ComputeHSignature(InitialPlan(request), charges);

  // Jobs: the band chosen last cycle (warm start; slot 0), then new classes
  // until max_classes bands.
  struct Job {
    int optimizer = 0;
    bool warm = false;
    const ClassPath* path = nullptr;  // nullptr: warm or straight fallback
  };
  std::vector<Job> jobs;
  HSignature warm_signature;
  bool have_warm = false;
  if (has_current_) {
    TebBandOptimizer* warm = Optimizer(0);
    warm->Prepare(request);
    if (!warm->band().IsEmpty()) {
      warm_signature = ComputeHSignature(BandPoints(warm->band()), charges);
      have_warm = true;
      jobs.push_back({0, true, nullptr});
    }
  }
  for (const ClassPath& path : paths) {
    if (static_cast<int>(jobs.size()) >= max_classes) break;
    if (have_warm && path.signature == warm_signature) continue;
    jobs.push_back({static_cast<int>(jobs.size()), false, &path});
  }
  const bool fallback = jobs.empty();
  if (fallback) {
    // No class around the inflated obstacles (e.g. the goal is walled in,
    // or a gap narrower than the inflation): teb's straight line (or the
    // global plan) as the one candidate.
    jobs.push_back({0, false, nullptr});
  }

  // Optimise every band; one optimiser per band, so the solves share
  // nothing but the read-only config, edge config and obstacles.  With
  // screening, every band gets the first selection_screening_iterations
  // outer iterations, and the selection_screening_keep best the rest
  // (below).
  const int outer = config_.no_outer_iterations;
  const int screen =
      jobs.size() > 1 && config_.selection_screening_iterations > 0
          ? std::min(config_.selection_screening_iterations, outer)
          : outer;
  for (const Job& job : jobs) Optimizer(job.optimizer);
  auto prepare_job = [&](size_t j) {
    const Job& job = jobs[j];
    TebBandOptimizer* optimizer = optimizers_[job.optimizer].get();
    optimizer->SetEdgeConfig(edge_config_);
    optimizer->SetEdgeHook(edge_hook_);
    if (!job.warm) {
      optimizer->Reset();
      PlanRequest init;
      init.start = request.start;
      init.goal = request.goal;
      init.global_plan =
          job.path != nullptr
              ? PathPoses(job.path->points, request.start, request.goal)
              : request.global_plan;
      optimizer->Prepare(init);
    }
    optimizer->SetObstacles(obstacles);
    optimizer->SetViaPoints(request.via_points);
    optimizer->SetStartVelocity(request.start_v, request.start_omega);
    optimizer->SetPreferredRotation(0);
  };
  // Read out, drop duplicates, select.
  auto read_out = [&](const TebBandOptimizer& optimizer, CandidateBand* c) {
    c->cost = optimizer.total_cost();
    c->trajectory = BandTrajectory(optimizer.band());
    c->clearance = BandCheckClearance(optimizer.band(), config_, obstacles);
    c->collides = !(c->clearance > 0.0);
    c->signature = ComputeHSignature(BandPoints(optimizer.band()), charges);
    c->initial_plan_class = c->signature == initial_signature;
  };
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
  std::vector<int> progress;
  std::vector<char> failed;
  RunScreening(
      static_cast<int>(jobs.size()), screen, outer, num_threads_,
      [&](size_t j, int i) {
        if (i == 0) prepare_job(j);
        return optimizers_[jobs[j].optimizer]->OptimizeIterations(i, i + 1);
      },
      [&](size_t j) {
        read_out(*optimizers_[jobs[j].optimizer], &candidates_[j]);
        return candidates_[j].collides ? std::numeric_limits<double>::infinity()
                                       : candidates_[j].cost;
      },
      &progress, &failed);
  for (size_t j = 0; j < jobs.size(); ++j) {
    CandidateBand& c = candidates_[j];
    c.outer_iterations = screen;
    c.solver_ok = progress[j] >= screen;
    // Failed within the screening iterations: the band as it was left.
    if (!c.solver_ok) read_out(*optimizers_[c.optimizer_index], &c);
  }
  // Finishes screened bands: the remaining outer iterations (from where the
  // screening left each), interleaved on the threads.
  auto finish = [&](const std::vector<int>& which) {
    std::vector<int> first, last;
    for (int b : which) {
      first.push_back(failed[b] ? outer : progress[b]);
      last.push_back(outer);
    }
    RunOuterIterations(first, last, num_threads_, [&](size_t k, int i) {
      const int b = which[k];
      const bool ok =
          optimizers_[candidates_[b].optimizer_index]->OptimizeIterations(
              i, i + 1);
      if (ok) {
        progress[b] = i + 1;
      } else {
        failed[b] = 1;
      }
      return ok;
    });
    for (int b : which) {
      CandidateBand& c = candidates_[b];
      c.solver_ok = !failed[b] && progress[b] == outer;
      c.outer_iterations = outer;
      c.screened_out = false;
      read_out(*optimizers_[c.optimizer_index], &c);
    }
  };
  // The class in use is the warm band's class after this cycle's solve.
  for (CandidateBand& c : candidates_) {
    c.current_class = have_warm && c.signature == candidates_[0].signature;
  }
  MarkDuplicateClasses(&candidates_);
  chosen_ = SelectCandidate(config_, &candidates_);
  if (screen < outer) {
    // Screened: the selection_screening_keep best by the screened selection
    // costs are finished and selected among; if all of them collide, the
    // next best one, until one does not or none is left.
    std::vector<int> order;
    for (size_t i = 0; i < candidates_.size(); ++i) {
      const CandidateBand& c = candidates_[i];
      if (c.solver_ok && !c.collides && !c.duplicate) {
        order.push_back(static_cast<int>(i));
      }
    }
    auto key = [&](int i) {
      const double cost = candidates_[i].selection_cost;
      return std::isfinite(cost) ? cost
                                 : std::numeric_limits<double>::infinity();
    };
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return key(a) < key(b); });
    for (CandidateBand& c : candidates_) c.screened_out = true;
    const size_t keep = std::min(
        order.size(), static_cast<size_t>(config_.selection_screening_keep));
    finish(std::vector<int>(order.begin(), order.begin() + keep));
    MarkDuplicateClasses(&candidates_);
    chosen_ = SelectCandidate(config_, &candidates_);
    for (size_t next = keep; chosen_ < 0 && next < order.size(); ++next) {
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
  const CandidateBand& chosen = candidates_[chosen_];
  const TebBandOptimizer& optimizer = *optimizers_[chosen.optimizer_index];

  if (!chosen.solver_ok) {
    result.status = PlanStatus::kFailed;
    result.reason = "solver failed: " + optimizer.last_result().message;
    result.trajectory = chosen.trajectory;
  } else {
    FinishBandResult(optimizer.band(), config_, obstacles, &result);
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
