#include "agents/orca.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "gtest/gtest.h"

namespace mpteb {
namespace agents {
namespace {

using Eigen::Vector2d;

constexpr double kDt = 0.05;
constexpr double kSpeed = 1.0;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Unit vector to the goal times kSpeed, slowed so as to stop on the goal in
// one step rather than overshoot it.
Vector2d Preferred(const Vector2d& position, const Vector2d& goal) {
  const Vector2d d = goal - position;
  const double distance = d.norm();
  if (distance < 1e-12) return Vector2d::Zero();
  return d * (std::min(kSpeed, distance / kDt) / distance);
}

struct Walker {
  OrcaAgent agent;
  Vector2d goal = Vector2d::Zero();
  // false: keeps its preferred velocity (or stands) whatever happens.
  bool avoids = true;
  // false: a zero preferred velocity (a standing person) instead of the
  // goal's.
  bool walks = true;
  // agent.radius is the body's radius plus this (ORCA's safety margin); the
  // clearances are measured on the body.
  double inflation = 0.0;
};

Walker MakeWalker(const Vector2d& start, const Vector2d& goal,
                  double radius = 0.3) {
  Walker w;
  w.agent.position = start;
  w.agent.radius = radius;
  w.goal = goal;
  return w;
}

Walker Standing(const Vector2d& position, bool reciprocal) {
  Walker w = MakeWalker(position, position);
  w.walks = false;
  w.agent.reciprocal = reciprocal;
  w.avoids = reciprocal;
  return w;
}

// What a run saw, over every step.
struct RunStats {
  double min_pair_clearance = kInf;  // centre distance - r_i - r_j
  double min_wall_clearance = kInf;  // obstacle distance - r_i
  double max_speed = 0.0;
  bool all_finite = true;
  int steps_to_arrive = -1;  // first step after which all are at their goals
};

// Every walker's velocity from the same state, then position += v dt.
void Step(std::vector<Walker>* walkers, const OrcaObstacles& obstacles,
          const OrcaParams& params, OrcaScratch* scratch) {
  const int n = static_cast<int>(walkers->size());
  std::vector<Vector2d> velocities(n);
  std::vector<OrcaAgent> others;
  for (int i = 0; i < n; ++i) {
    const Walker& w = (*walkers)[i];
    const Vector2d preferred =
        w.walks ? Preferred(w.agent.position, w.goal) : Vector2d::Zero();
    if (!w.avoids) {
      velocities[i] = preferred;
      continue;
    }
    others.clear();
    for (int j = 0; j < n; ++j) {
      if (j != i) others.push_back((*walkers)[j].agent);
    }
    velocities[i] = OrcaVelocity(w.agent, preferred, kSpeed, others, obstacles,
                                 params, kDt, scratch);
  }
  for (int i = 0; i < n; ++i) {
    (*walkers)[i].agent.velocity = velocities[i];
    (*walkers)[i].agent.position += velocities[i] * kDt;
  }
}

bool AllArrived(const std::vector<Walker>& walkers, double tolerance) {
  for (const Walker& w : walkers) {
    if (w.walks && (w.agent.position - w.goal).norm() > tolerance) {
      return false;
    }
  }
  return true;
}

void Record(const std::vector<Walker>& walkers, const Obstacles& shapes,
            RunStats* stats) {
  for (size_t i = 0; i < walkers.size(); ++i) {
    const OrcaAgent& a = walkers[i].agent;
    const double ra = a.radius - walkers[i].inflation;
    stats->all_finite =
        stats->all_finite && a.position.allFinite() && a.velocity.allFinite();
    stats->max_speed = std::max(stats->max_speed, a.velocity.norm());
    for (size_t j = i + 1; j < walkers.size(); ++j) {
      const OrcaAgent& b = walkers[j].agent;
      const double rb = b.radius - walkers[j].inflation;
      stats->min_pair_clearance =
          std::min(stats->min_pair_clearance,
                   (a.position - b.position).norm() - ra - rb);
    }
    for (const Obstacle& o : shapes) {
      stats->min_wall_clearance =
          std::min(stats->min_wall_clearance, o.Distance(a.position) - ra);
    }
  }
}

// Steps until all walkers are within 0.05 m of their goals or `steps` have
// passed.  `each_step` (may be empty) sees the walkers after every step.
template <typename F>
RunStats Simulate(std::vector<Walker>* walkers, const Obstacles& shapes,
                  int steps, F each_step,
                  const OrcaParams& params = OrcaParams()) {
  const OrcaObstacles obstacles(shapes);
  OrcaScratch scratch;
  RunStats stats;
  Record(*walkers, shapes, &stats);
  for (int k = 0; k < steps; ++k) {
    Step(walkers, obstacles, params, &scratch);
    Record(*walkers, shapes, &stats);
    each_step(*walkers);
    if (stats.steps_to_arrive < 0 && AllArrived(*walkers, 0.05)) {
      stats.steps_to_arrive = k + 1;
    }
  }
  return stats;
}

RunStats Simulate(std::vector<Walker>* walkers, const Obstacles& shapes,
                  int steps) {
  return Simulate(walkers, shapes, steps, [](const std::vector<Walker>&) {});
}

// 1. A lone agent.

TEST(OrcaVelocity, LoneAgentGetsItsPreferredVelocity) {
  OrcaAgent self;
  self.position = Vector2d(1.0, 2.0);
  self.velocity = Vector2d(-0.7, 0.2);
  const OrcaObstacles none;
  const Vector2d preferred(0.3, -0.4);
  EXPECT_EQ(
      OrcaVelocity(self, preferred, 1.0, {}, none, OrcaParams(), kDt, nullptr),
      preferred);
  // A neighbour beyond neighbor_dist, heading straight at it, is ignored.
  OrcaAgent far;
  far.position = self.position + Vector2d(10.5, 0.0);
  far.velocity = Vector2d(-1.0, 0.0);
  EXPECT_EQ(OrcaVelocity(self, preferred, 1.0, {far}, none, OrcaParams(), kDt,
                         nullptr),
            preferred);
  // Faster than max_speed: cut to max_speed along its direction.
  const Vector2d fast = OrcaVelocity(self, Vector2d(3.0, 4.0), 1.0, {}, none,
                                     OrcaParams(), kDt, nullptr);
  EXPECT_NEAR(fast.x(), 0.6, 1e-15);
  EXPECT_NEAR(fast.y(), 0.8, 1e-15);
}

// 2. Two agents head-on.

// Each takes half, so the motion is symmetric about the origin.  Returns
// the run's statistics and the largest |p_1 + p_2| seen.
RunStats HeadOn(double offset, double* worst_asymmetry) {
  std::vector<Walker> walkers = {
      MakeWalker(Vector2d(-4.0, offset), Vector2d(4.0, offset)),
      MakeWalker(Vector2d(4.0, -offset), Vector2d(-4.0, -offset))};
  *worst_asymmetry = 0.0;
  return Simulate(&walkers, {}, 400, [&](const std::vector<Walker>& w) {
    *worst_asymmetry = std::max(
        *worst_asymmetry, (w[0].agent.position + w[1].agent.position).norm());
  });
}

TEST(OrcaVelocity, HeadOnPairPassesSymmetrically) {
  for (const double offset : {0.05, 0.2}) {
    double worst_asymmetry;
    const RunStats stats = HeadOn(offset, &worst_asymmetry);
    EXPECT_TRUE(stats.all_finite);
    EXPECT_GE(stats.min_pair_clearance, -0.01) << "offset " << offset;
    EXPECT_LE(worst_asymmetry, 1e-9) << "offset " << offset;
    EXPECT_GT(stats.steps_to_arrive, 0) << "offset " << offset;
    EXPECT_LT(stats.steps_to_arrive * kDt, 12.0) << "offset " << offset;
  }
}

TEST(OrcaVelocity, ExactlyHeadOnPairStopsShortWithoutOverlap) {
  // Centres and goals on one line: the velocity obstacle's closest boundary
  // point is straight behind (its cut-off disc), so both only brake, for
  // ever: the paper's symmetric deadlock.  Safe and symmetric, no arrival.
  double worst_asymmetry;
  const RunStats stats = HeadOn(0.0, &worst_asymmetry);
  EXPECT_TRUE(stats.all_finite);
  EXPECT_GE(stats.min_pair_clearance, -0.01);
  EXPECT_LE(worst_asymmetry, 1e-9);
  EXPECT_LT(stats.steps_to_arrive, 0);
}

// 3. Responsibility.

TEST(OrcaVelocity, NonReciprocalNeighbourDoublesTheAvoidance) {
  // One call: approaching head-on, slightly offset, and preferring to keep
  // its velocity; the speed limit does not bind.  The new velocity is the
  // current one moved by u/2 (reciprocal) or u (not).
  OrcaAgent self;
  self.velocity = Vector2d(1.0, 0.0);
  OrcaAgent other;
  other.position = Vector2d(2.0, 0.1);
  other.velocity = Vector2d(-1.0, 0.0);
  const OrcaObstacles none;
  const Vector2d half = OrcaVelocity(self, self.velocity, 3.0, {other}, none,
                                     OrcaParams(), kDt, nullptr);
  other.reciprocal = false;
  const Vector2d full = OrcaVelocity(self, self.velocity, 3.0, {other}, none,
                                     OrcaParams(), kDt, nullptr);
  EXPECT_GT((half - self.velocity).norm(), 0.05);
  EXPECT_NEAR((full - self.velocity).x(), 2.0 * (half - self.velocity).x(),
              1e-12);
  EXPECT_NEAR((full - self.velocity).y(), 2.0 * (half - self.velocity).y(),
              1e-12);
}

TEST(OrcaVelocity, PassesAStandingNonReciprocalAgent) {
  std::vector<Walker> walkers = {
      MakeWalker(Vector2d(-4.0, 0.0), Vector2d(4.0, 0.0)),
      Standing(Vector2d(0.0, 0.05), /*reciprocal=*/false)};
  const RunStats stats = Simulate(&walkers, {}, 400);
  EXPECT_EQ(walkers[1].agent.position, Vector2d(0.0, 0.05));
  EXPECT_GE(stats.min_pair_clearance, -0.01);
  EXPECT_GT(stats.steps_to_arrive, 0);
}

// The walker's largest distance from the line it wants to keep, passing a
// neighbour on the mirror path that avoids (reciprocal) or walks straight
// through (not reciprocal).
double Deviation(bool reciprocal, double* min_clearance) {
  std::vector<Walker> walkers = {
      MakeWalker(Vector2d(-4.0, 0.05), Vector2d(4.0, 0.05)),
      MakeWalker(Vector2d(4.0, -0.05), Vector2d(-4.0, -0.05))};
  walkers[1].agent.reciprocal = reciprocal;
  walkers[1].avoids = reciprocal;
  double deviation = 0.0;
  const RunStats stats =
      Simulate(&walkers, {}, 400, [&](const std::vector<Walker>& w) {
        deviation =
            std::max(deviation, std::abs(w[0].agent.position.y() - 0.05));
      });
  EXPECT_GT(stats.steps_to_arrive, 0);
  *min_clearance = stats.min_pair_clearance;
  return deviation;
}

TEST(OrcaVelocity, TakesAllOfTheAvoidanceFromANonReciprocalAgent) {
  double clearance_reciprocal;
  double clearance_not;
  const double reciprocal = Deviation(true, &clearance_reciprocal);
  const double not_reciprocal = Deviation(false, &clearance_not);
  EXPECT_GE(clearance_reciprocal, -0.01);
  EXPECT_GE(clearance_not, -0.01);
  EXPECT_GT(not_reciprocal, 1.5 * reciprocal);
}

// 4. CrowdNav's circle crossing.

// n agents evenly on a circle, each walking to the antipode of its start.
// CrowdNav jitters the starts (here uniformly within +-jitter per
// coordinate, seeded) and gives ORCA every radius plus 0.01 m
// (`inflation`).
RunStats CircleCrossing(int n, double circle_radius, double jitter,
                        double inflation, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> noise(-jitter, jitter);
  std::vector<Walker> walkers;
  for (int i = 0; i < n; ++i) {
    const double angle = 2.0 * M_PI * i / n;
    Vector2d start = circle_radius * Vector2d(std::cos(angle), std::sin(angle));
    start.x() += noise(rng);
    start.y() += noise(rng);
    Walker w = MakeWalker(start, -start, 0.3 + inflation);
    w.inflation = inflation;
    walkers.push_back(w);
  }
  return Simulate(&walkers, {}, static_cast<int>(30.0 / kDt));
}

TEST(OrcaVelocity, TwentyAgentsCrossACircleOfFourMetres) {
  for (uint32_t seed = 1; seed <= 5; ++seed) {
    const RunStats stats = CircleCrossing(20, 4.0, 0.01, 0.01, seed);
    EXPECT_TRUE(stats.all_finite) << "seed " << seed;
    EXPECT_GE(stats.min_pair_clearance, -0.01) << "seed " << seed;
    EXPECT_GT(stats.steps_to_arrive, 0) << "seed " << seed;
    EXPECT_LE(stats.max_speed, kSpeed + 1e-9) << "seed " << seed;
  }
}

TEST(OrcaVelocity, PerfectlySymmetricCircleLocksWithoutOverlap) {
  // Without jitter every agent stays on its radial line, and the shrinking
  // ring closes the gaps between side neighbours: ORCA lets them close at
  // most gap / time_horizon, so the ring slows exponentially and locks
  // when the bodies touch (at a radius of about 1.9 m), short of the goals.
  // It never overlaps.  This is the paper's algorithm, not a defect of the
  // implementation; callers break the symmetry (CrowdNav jitters starts).
  const RunStats stats = CircleCrossing(20, 4.0, 0.0, 0.0, 1);
  EXPECT_TRUE(stats.all_finite);
  EXPECT_GE(stats.min_pair_clearance, -0.01);
  EXPECT_LT(stats.steps_to_arrive, 0);
}

TEST(OrcaVelocity, TwentyAgentsOnACircleOfTwoMetresDoNotOverlap) {
  // Initial gaps of 0.028 m: the ring locks at once (see above), exactly
  // or jittered, so arrival is not expected; no overlap beyond 0.01 m.
  for (const double jitter : {0.0, 0.01}) {
    const RunStats stats = CircleCrossing(20, 2.0, jitter, 0.0, 1);
    EXPECT_TRUE(stats.all_finite) << "jitter " << jitter;
    EXPECT_GE(stats.min_pair_clearance, -0.01) << "jitter " << jitter;
  }
}

// 5. Walls and boxes.

TEST(OrcaVelocity, PassesAStandingPersonInACorridor) {
  // 2 m wide.  Near the middle, and near a wall: the walker keeps 0.1 m
  // from the lower wall and the person stands 0.35 m above it, so the
  // walker's way past (the side it would take in the open) is along that
  // wall, which must hold it while the person steps aside.
  const Obstacles walls = {Obstacle::Segment(-6.0, -1.0, 6.0, -1.0),
                           Obstacle::Segment(6.0, 1.0, -6.0, 1.0)};
  struct Case {
    Vector2d start, goal, person;
  };
  for (const Case& c : {Case{{-4.0, 0.0}, {4.0, 0.0}, {0.0, 0.1}},
                        Case{{-4.0, -0.6}, {4.0, -0.65}, {0.0, -0.35}}}) {
    std::vector<Walker> walkers = {MakeWalker(c.start, c.goal),
                                   Standing(c.person, /*reciprocal=*/true)};
    const RunStats stats = Simulate(&walkers, walls, 600);
    EXPECT_TRUE(stats.all_finite);
    EXPECT_GE(stats.min_pair_clearance, -0.05) << c.person.transpose();
    EXPECT_GE(stats.min_wall_clearance, -0.01) << c.person.transpose();
    EXPECT_GT(stats.steps_to_arrive, 0) << c.person.transpose();
  }
}

TEST(OrcaVelocity, WalksAroundABoxCornerEitherOrientation) {
  const std::vector<Vector2d> ccw = {
      {0.0, 0.0}, {2.0, 0.0}, {2.0, 2.0}, {0.0, 2.0}};
  const std::vector<Vector2d> cw(ccw.rbegin(), ccw.rend());
  for (const auto& box : {ccw, cw}) {
    const Obstacles shapes = {Obstacle::Polygon(box)};
    // The straight line to the goal cuts through the box's upper-left
    // corner.
    std::vector<Walker> walkers = {
        MakeWalker(Vector2d(-1.0, 0.5), Vector2d(1.0, 3.0))};
    const RunStats stats = Simulate(&walkers, shapes, 400);
    EXPECT_TRUE(stats.all_finite);
    EXPECT_GE(stats.min_wall_clearance, -0.01);
    EXPECT_GT(stats.steps_to_arrive, 0);
  }
}

TEST(OrcaVelocity, StaysOutOfANonConvexCorner) {
  // An L whose inner (non-convex) corner is at (1, 1); the goal is that
  // corner, so the agent is pressed into it by both walls.
  const std::vector<Vector2d> ell = {{0.0, 0.0}, {3.0, 0.0}, {3.0, 1.0},
                                     {1.0, 1.0}, {1.0, 3.0}, {0.0, 3.0}};
  const std::vector<Vector2d> reversed(ell.rbegin(), ell.rend());
  for (const auto& polygon : {ell, reversed}) {
    const Obstacles shapes = {Obstacle::Polygon(polygon)};
    std::vector<Walker> walkers = {
        MakeWalker(Vector2d(2.5, 2.8), Vector2d(1.0, 1.0))};
    const RunStats stats = Simulate(&walkers, shapes, 300);
    EXPECT_TRUE(stats.all_finite);
    EXPECT_GE(stats.min_wall_clearance, -0.01);
    // It gets into the corner, not stuck far from it.
    EXPECT_LT((walkers[0].agent.position - Vector2d(1.3, 1.3)).norm(), 0.1);
  }
}

TEST(OrcaVelocity, AvoidsACirclePillarWithFullResponsibility) {
  const Obstacles shapes = {Obstacle::Circle(0.0, 0.05, 0.4)};
  std::vector<Walker> walkers = {
      MakeWalker(Vector2d(-4.0, 0.0), Vector2d(4.0, 0.0))};
  const RunStats stats = Simulate(&walkers, shapes, 400);
  EXPECT_GE(stats.min_wall_clearance, -0.01);
  EXPECT_GT(stats.steps_to_arrive, 0);
}

// The smallest clearance (distance to the nearest shape minus the radius)
// of `self` moving at v for the obstacle horizon.
double ClearanceOverHorizon(const OrcaAgent& self, const Vector2d& v,
                            const Obstacles& shapes) {
  const double horizon = OrcaParams().time_horizon_obst;
  double worst = kInf;
  for (int k = 0; k <= 200; ++k) {
    const Vector2d p = self.position + v * (horizon * k / 200);
    for (const Obstacle& o : shapes) {
      worst = std::min(worst, o.Distance(p) - self.radius);
    }
  }
  return worst;
}

// The obstacle half-planes exclude each edge's truncated velocity obstacle
// (RVO2's construction with its foreign legs): from any state clear of the
// obstacles, the new velocity held for time_horizon_obst stays clear, when
// no agent competes.  Shapes in separate cells of a grid (the construction
// assumes obstacles do not overlap each other): boxes, segments and a
// non-convex polygon.
TEST(OrcaVelocity, ObstacleHalfPlanesKeepClearForTheHorizon) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int checked = 0;
  for (int trial = 0; trial < 6000; ++trial) {
    Obstacles shapes;
    for (int cell = 0; cell < 3; ++cell) {
      const Vector2d corner(3.0 * cell - 4.5 + 0.5 * unit(rng),
                            -1.0 + 0.5 * unit(rng));
      const double w = 0.3 + 0.9 * std::abs(unit(rng));
      const double h = 0.3 + 0.9 * std::abs(unit(rng));
      switch ((trial + cell) % 3) {
        case 0:
          shapes.push_back(Obstacle::Polygon({corner, corner + Vector2d(w, 0),
                                              corner + Vector2d(w, h),
                                              corner + Vector2d(0, h)}));
          break;
        case 1:
          shapes.push_back(Obstacle::Segment(corner.x(), corner.y(),
                                             corner.x() + w * unit(rng) + 1.0,
                                             corner.y() + 2.0 * h * unit(rng)));
          break;
        case 2:  // a notch at the top, non-convex at corner + (w/2, h/2)
          shapes.push_back(Obstacle::Polygon(
              {corner, corner + Vector2d(w, 0), corner + Vector2d(w, h),
               corner + Vector2d(0.5 * w, 0.5 * h), corner + Vector2d(0, h)}));
          break;
      }
    }
    OrcaAgent self;
    self.position = Vector2d(5.0 * unit(rng), 3.0 * unit(rng));
    self.velocity = Vector2d(unit(rng), unit(rng));
    self.radius = 0.2 + 0.2 * std::abs(unit(rng));
    const Vector2d preferred(unit(rng), unit(rng));
    if (ClearanceOverHorizon(self, Vector2d::Zero(), shapes) < 0.01) continue;
    const Vector2d v =
        OrcaVelocity(self, preferred, 1.0, {}, OrcaObstacles(shapes),
                     OrcaParams(), kDt, nullptr);
    ASSERT_GE(ClearanceOverHorizon(self, v, shapes), -1e-6)
        << "trial " << trial;
    ++checked;
  }
  EXPECT_GT(checked, 4000);
}

// Two states of the same kind of scene, found by running that test over
// 300,000 trials, where RVO2's construction lets the agent into an
// obstacle within the horizon.

TEST(OrcaVelocity, AnEdgeCoveredByAnotherObstacleKeepsItsHalfPlane) {
  // The box's left edge is excluded already by the notched polygon's line,
  // so RVO2 skips it; the bottom edge, whose velocity projects on its
  // foreign leg, relied on it.  RVO2 gives v = (0.60, 0.19), into the box
  // after 3 s.
  const Obstacles shapes = {
      Obstacle::Polygon({{-1.2333550235152353, -1.3173278395084334},
                         {-0.11000682003575668, -1.3173278395084334},
                         {-0.11000682003575668, -0.28924272395750883},
                         {-0.67168092177549599, -0.80328528173297109},
                         {-1.2333550235152353, -0.28924272395750883}}),
      Obstacle::Polygon({{1.1158254741897371, -0.93152250899772804},
                         {1.923388771054527, -0.93152250899772804},
                         {1.923388771054527, -0.28896991540471106},
                         {1.1158254741897371, -0.28896991540471106}})};
  OrcaAgent self;
  self.position = Vector2d(-0.42907783254847343, -1.6814415361930684);
  self.velocity = Vector2d(0.15315319574397934, 0.26659577248271193);
  self.radius = 0.25440569361642074;
  const Vector2d v =
      OrcaVelocity(self, Vector2d(0.58441077934150876, 0.24359604451812067),
                   1.0, {}, OrcaObstacles(shapes), OrcaParams(), kDt, nullptr);
  EXPECT_GE(ClearanceOverHorizon(self, v, shapes), -1e-6) << v.transpose();
}

TEST(OrcaVelocity, ObstacleLinesMeetingOnlyAtRestStopTheAgent) {
  // The obstacle half-planes leave only v = 0, which rounding loses:
  // RVO2's 2-D program fails on an obstacle line and it goes on with
  // v = (-0.46, -0.35), into the notched polygon.  Relaxing the obstacle
  // lines by their least violation gives v = 0 (to 1e-7).
  const Obstacles shapes = {
      Obstacle::Segment(-4.2658008869289015, -0.92977667361063077,
                        -3.2554532008598169, -0.73453240691475408),
      Obstacle::Polygon({{-1.6704916001772736, -1.0053526982495746},
                         {-1.1287078151335213, -1.0053526982495746},
                         {-1.1287078151335213, 0.010364270958031607},
                         {-1.3995997076553974, -0.49749421364577151},
                         {-1.6704916001772736, 0.010364270958031607}}),
      Obstacle::Polygon({{1.4287156667983556, -1.1119698088917047},
                         {2.1353889812912117, -1.1119698088917047},
                         {2.1353889812912117, -0.085817309197412595},
                         {1.4287156667983556, -0.085817309197412595}})};
  OrcaAgent self;
  self.position = Vector2d(-0.87543619339150447, 1.0385978473773541);
  self.velocity = Vector2d(-0.41655946837670366, -0.94663576254413484);
  self.radius = 0.33385983292772181;
  const Vector2d v =
      OrcaVelocity(self, Vector2d(-0.17202617249559582, -0.73489468447603856),
                   1.0, {}, OrcaObstacles(shapes), OrcaParams(), kDt, nullptr);
  EXPECT_LE(v.norm(), 1e-7);
  EXPECT_GE(ClearanceOverHorizon(self, v, shapes), -1e-6) << v.transpose();
}

// 6. Degenerate inputs.

void ExpectValid(const Vector2d& v, double max_speed) {
  EXPECT_TRUE(v.allFinite()) << v.transpose();
  EXPECT_LE(v.norm(), max_speed + 1e-9);
}

TEST(OrcaVelocity, DegenerateInputsGiveFiniteVelocities) {
  const OrcaParams params;
  const OrcaObstacles none;
  OrcaAgent self;
  self.position = Vector2d(1.0, 1.0);
  // Coincident agents, at rest and moving.
  OrcaAgent twin = self;
  ExpectValid(OrcaVelocity(self, Vector2d(1.0, 0.0), 1.0, {twin}, none, params,
                           kDt, nullptr),
              1.0);
  ExpectValid(OrcaVelocity(self, Vector2d::Zero(), 1.0, {twin, twin}, none,
                           params, kDt, nullptr),
              1.0);
  twin.velocity = Vector2d(0.5, -0.5);
  ExpectValid(OrcaVelocity(self, Vector2d(1.0, 0.0), 1.0, {twin}, none, params,
                           kDt, nullptr),
              1.0);
  // Zero preferred velocity, zero radii.
  OrcaAgent point = self;
  point.radius = 0.0;
  ExpectValid(OrcaVelocity(point, Vector2d::Zero(), 1.0, {point}, none, params,
                           kDt, nullptr),
              1.0);

  // Inside a box, on its edge, on its vertex, and on a wall segment (and
  // its end): with a neighbour pushing towards the obstacle.
  const OrcaObstacles shapes(
      {Obstacle::Polygon({{0.0, 0.0}, {2.0, 0.0}, {2.0, 2.0}, {0.0, 2.0}}),
       Obstacle::Segment(4.0, 0.0, 6.0, 0.0)});
  for (const Vector2d& p :
       {Vector2d(1.0, 1.0), Vector2d(1.0, 0.0), Vector2d(2.0, 2.0),
        Vector2d(1.0, 0.2), Vector2d(5.0, 0.0), Vector2d(4.0, 0.0),
        Vector2d(5.0, 1e-12)}) {
    OrcaAgent a;
    a.position = p;
    a.velocity = Vector2d(0.3, -0.9);
    OrcaAgent pusher;
    pusher.position = p + Vector2d(0.0, 0.5);
    pusher.velocity = Vector2d(0.0, -1.0);
    ExpectValid(OrcaVelocity(a, Vector2d(0.0, -1.0), 1.0, {pusher}, shapes,
                             params, kDt, nullptr),
                1.0);
    ExpectValid(OrcaVelocity(a, Vector2d::Zero(), 1.0, {}, shapes, params, kDt,
                             nullptr),
                1.0);
  }

  // max_speed 0: stands.
  OrcaAgent other;
  other.position = self.position + Vector2d(0.4, 0.0);
  other.velocity = Vector2d(-1.0, 0.0);
  const Vector2d still = OrcaVelocity(self, Vector2d(1.0, 0.0), 0.0, {other},
                                      shapes, params, kDt, nullptr);
  EXPECT_TRUE(still.allFinite());
  EXPECT_LE(still.norm(), 1e-12);
}

TEST(OrcaVelocity, ZeroLengthSegmentIsAPointToAvoid) {
  const Obstacles shapes = {Obstacle::Segment(0.0, 0.05, 0.0, 0.05)};
  const OrcaObstacles obstacles(shapes);
  EXPECT_TRUE(obstacles.vertices().empty());
  ASSERT_EQ(obstacles.discs().size(), 1u);
  EXPECT_EQ(obstacles.discs()[0].radius, 0.0);
  std::vector<Walker> walkers = {
      MakeWalker(Vector2d(-3.0, 0.0), Vector2d(3.0, 0.0))};
  const RunStats stats = Simulate(&walkers, shapes, 300);
  EXPECT_TRUE(stats.all_finite);
  EXPECT_GE(stats.min_wall_clearance, -0.01);
  EXPECT_GT(stats.steps_to_arrive, 0);
}

TEST(OrcaVelocity, InfeasibleProgramMinimisesTheLargestViolation) {
  // Squeezed between two overlapping neighbours on the x axis: each one's
  // half-plane asks to leave it within dt, which no velocity does for both.
  // The 3-D program balances the two violations: no motion along x, even
  // though the agent prefers +x.
  OrcaAgent self;
  OrcaAgent left;
  left.position = Vector2d(-0.5, 0.0);
  OrcaAgent right;
  right.position = Vector2d(0.5, 0.0);
  const Vector2d v = OrcaVelocity(self, Vector2d(1.0, 0.0), 1.0, {left, right},
                                  OrcaObstacles(), OrcaParams(), kDt, nullptr);
  ExpectValid(v, 1.0);
  EXPECT_NEAR(v.x(), 0.0, 1e-9);
}

TEST(OrcaVelocity, UsesTheNearestMaxNeighbors) {
  OrcaAgent self;
  self.velocity = Vector2d(1.0, 0.0);
  OrcaAgent near;
  near.position = Vector2d(1.5, 0.2);
  near.velocity = Vector2d(-1.0, 0.0);
  OrcaAgent far;
  far.position = Vector2d(1.8, -0.3);
  far.velocity = Vector2d(-1.0, 0.0);
  OrcaParams params;
  params.max_neighbors = 1;
  const OrcaObstacles none;
  const Vector2d both = OrcaVelocity(self, self.velocity, 1.0, {far, near},
                                     none, params, kDt, nullptr);
  const Vector2d only_near = OrcaVelocity(self, self.velocity, 1.0, {near},
                                          none, params, kDt, nullptr);
  EXPECT_EQ(both, only_near);
  params.max_neighbors = 2;
  const Vector2d two = OrcaVelocity(self, self.velocity, 1.0, {far, near}, none,
                                    params, kDt, nullptr);
  EXPECT_GT((two - only_near).norm(), 1e-3);
}

TEST(OrcaVelocity, ChecksProgrammerErrors) {
  const OrcaObstacles none;
  OrcaAgent self;
  OrcaAgent bad = self;
  bad.radius = -0.1;
  EXPECT_DEATH(OrcaVelocity(bad, Vector2d::Zero(), 1.0, {}, none, OrcaParams(),
                            kDt, nullptr),
               "radius");
  EXPECT_DEATH(OrcaVelocity(self, Vector2d::Zero(), 1.0, {bad}, none,
                            OrcaParams(), kDt, nullptr),
               "radius");
  EXPECT_DEATH(OrcaVelocity(self, Vector2d::Zero(), 1.0, {}, none, OrcaParams(),
                            0.0, nullptr),
               "dt");
  EXPECT_DEATH(OrcaVelocity(self, Vector2d::Zero(), -1.0, {}, none,
                            OrcaParams(), kDt, nullptr),
               "max_speed");
  OrcaParams params;
  params.time_horizon = 0.0;
  EXPECT_DEATH(
      OrcaVelocity(self, Vector2d::Zero(), 1.0, {}, none, params, kDt, nullptr),
      "time_horizon");
  EXPECT_DEATH(OrcaVelocity(self, Vector2d(NAN, 0.0), 1.0, {}, none,
                            OrcaParams(), kDt, nullptr),
               "preferred_velocity");
}

// 7. Determinism.

TEST(OrcaVelocity, IsDeterministicAndIndependentOfNeighbourOrder) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coordinate(-2.5, 2.5);
  std::uniform_real_distribution<double> speed(-1.0, 1.0);
  std::vector<OrcaAgent> agents(15);
  for (OrcaAgent& a : agents) {
    a.position = Vector2d(coordinate(rng), coordinate(rng));
    a.velocity = Vector2d(speed(rng), speed(rng));
    a.radius = 0.2 + 0.2 * std::abs(speed(rng));
    a.reciprocal = speed(rng) > -0.6;
  }
  const OrcaObstacles obstacles(
      {Obstacle::Polygon({{3.0, -1.0}, {4.0, -1.0}, {4.0, 1.0}, {3.0, 1.0}}),
       Obstacle::Segment(-3.0, -3.0, 3.0, -3.0), Obstacle::Circle(-3, 1, 0.3)});
  OrcaParams params;
  params.max_neighbors = 6;
  OrcaScratch scratch;
  for (size_t i = 0; i < agents.size(); ++i) {
    std::vector<OrcaAgent> others;
    for (size_t j = 0; j < agents.size(); ++j) {
      if (j != i) others.push_back(agents[j]);
    }
    const Vector2d preferred = -agents[i].position.normalized();
    const Vector2d first = OrcaVelocity(agents[i], preferred, 1.0, others,
                                        obstacles, params, kDt, nullptr);
    ExpectValid(first, 1.0);
    // Bit for bit, with or without a (reused) scratch.
    EXPECT_EQ(OrcaVelocity(agents[i], preferred, 1.0, others, obstacles, params,
                           kDt, &scratch),
              first);
    EXPECT_EQ(OrcaVelocity(agents[i], preferred, 1.0, others, obstacles, params,
                           kDt, &scratch),
              first);
    std::shuffle(others.begin(), others.end(), rng);
    const Vector2d shuffled = OrcaVelocity(agents[i], preferred, 1.0, others,
                                           obstacles, params, kDt, &scratch);
    EXPECT_NEAR(shuffled.x(), first.x(), 1e-12);
    EXPECT_NEAR(shuffled.y(), first.y(), 1e-12);
  }
}

TEST(OrcaVelocity, SameRunTwiceIsIdentical) {
  std::vector<Walker> a;
  for (int i = 0; i < 8; ++i) {
    const double angle = 2.0 * M_PI * i / 8;
    const Vector2d start = 3.0 * Vector2d(std::cos(angle), std::sin(angle));
    a.push_back(MakeWalker(start, -start));
  }
  std::vector<Walker> b = a;
  Simulate(&a, {}, 200);
  Simulate(&b, {}, 200);
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].agent.position, b[i].agent.position);
    EXPECT_EQ(a[i].agent.velocity, b[i].agent.velocity);
  }
}

}  // namespace
}  // namespace agents
}  // namespace mpteb
