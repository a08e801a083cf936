#include "planners/mpteb_planner.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "framework/input_error.h"
#include "gtest/gtest.h"
#include "planners/evasion.h"
#include "planners/homotopy_planner.h"
#include "planners/planner_factory.h"
#include "planners/teb_planner.h"
#include "terms/builtin_terms.h"
#include "terms/term_priority_side.h"
#include "tests/planners/test_people.h"
#include "vertices/vertex_human.h"

namespace mpteb {
namespace {

// An MP-TEB config from its `mpteb:` section.
MptebConfig Config(const std::string& section) {
  return ReadPlannerParams(YAML::Load("mpteb: " + section), "test.yaml").mpteb;
}

// The edges of type `name` the result's band held after its last solve.
int Edges(const PlanResult& result, const std::string& name) {
  const auto it = result.edges_per_type.find(name);
  return it == result.edges_per_type.end() ? 0 : it->second;
}

// Robot at the origin heading +x to (8, 0); a person 5 m ahead walking
// straight at it.
PlanRequest HeadOn() {
  PlanRequest request;
  request.start = {0.0, 0.0, 0.0};
  request.goal = {8.0, 0.0, 0.0};
  request.people = {Walker(1, {5.0, 0.0}, {-0.8, 0.0})};
  return request;
}

// A planner is called at 10 Hz and warm-starts from its previous band: a
// few calls on the same request give the solver the iterations a cold
// start lacks (teb's 4 x 5 per call).
PlanResult PlanCycles(LocalPlanner* planner, const PlanRequest& request,
                      int cycles = 5) {
  PlanResult result;
  for (int i = 0; i < cycles; ++i) result = planner->Plan(request);
  return result;
}

// The person's lateral offset in the robot's frame at the band sample
// closest to them (> 0: on the robot's left), and that distance.
void ClosestApproach(const PlanResult& r, const PredictedPerson& p,
                     double* lateral, double* distance) {
  *distance = 1e9;
  for (const TrajectoryPoint& t : r.trajectory) {
    const Eigen::Vector2d q = p.PositionAt(t.t);
    const double d = (q - Eigen::Vector2d(t.x, t.y)).norm();
    if (d < *distance) {
      *distance = d;
      *lateral =
          std::cos(t.theta) * (q.y() - t.y) - std::sin(t.theta) * (q.x() - t.x);
    }
  }
}

TEST(MptebPlanner, PassesAnOncomingPersonOnThePrioritySide) {
  MptebConfig right;
  MptebPlanner planner(Robot(), right);
  const PlanRequest request = HeadOn();
  const PlanResult result = PlanCycles(&planner, request);
  ASSERT_EQ(result.status, PlanStatus::kOk) << result.reason;
  double lateral = 0.0;
  double distance = 0.0;
  ClosestApproach(result, request.people[0], &lateral, &distance);
  // Right-hand traffic: the robot keeps right, the person passes on its left.
  // (Measured 0.17 m after 5 cycles: lateral moves of a band converge slowly
  // under teb's 4 x 5 iterations; the closed loop keeps replanning.)
  EXPECT_GT(lateral, 0.1);
  EXPECT_GT(Edges(result, "priority_side"), 0);

  MptebConfig left = right;
  left.traffic_side = "left";
  MptebPlanner mirrored(Robot(), left);
  const PlanResult other = PlanCycles(&mirrored, request);
  ASSERT_EQ(other.status, PlanStatus::kOk) << other.reason;
  ClosestApproach(other, request.people[0], &lateral, &distance);
  EXPECT_LT(lateral, -0.1);
}

// TEB without the social edges is MP-TEB's own base, hteb, with the person
// as a constant-velocity obstacle (the teb planner, which now starts its
// band around the person, keeps ~0.80 m here; mpteb more than hteb).
// Measured after these 5 cycles: hteb 0.57 m, mpteb 0.63 m (0.80 m with
// the priority weight 2 and range 4 m of before 2026-12-17; the band's lateral
// move is slow to converge, see PassesAnOncomingPersonOnThePrioritySide,
// the closed loop keeps replanning: ClosedLoopHeadOnKeepsMoreDistance).
TEST(MptebPlanner, KeepsMoreDistanceThanTebWithoutSocialEdges) {
  const PlanRequest request = HeadOn();
  HomotopyTebPlanner teb(Robot());
  const PlanResult plain = PlanCycles(&teb, request);
  MptebPlanner mpteb(Robot(), MptebConfig());
  const PlanResult social = PlanCycles(&mpteb, request);
  ASSERT_EQ(plain.status, PlanStatus::kOk) << plain.reason;
  ASSERT_EQ(social.status, PlanStatus::kOk) << social.reason;
  double lateral = 0.0;
  double plain_distance = 0.0;
  double social_distance = 0.0;
  ClosestApproach(plain, request.people[0], &lateral, &plain_distance);
  ClosestApproach(social, request.people[0], &lateral, &social_distance);
  EXPECT_GT(social_distance, plain_distance + 0.05)
      << "hteb " << plain_distance << " mpteb " << social_distance;
  // The social terms show in the cost breakdown.
  EXPECT_GT(social.cost_per_edge_type.count("predicted_human"), 0u);
  EXPECT_EQ(plain.cost_per_edge_type.count("predicted_human"), 0u);
}

// The head-on walker with a prediction biased 1 m to the robot's left (as
// a predictor biased away from the robot): the band keeps its clearance
// from the prediction and passes the person close; with the
// constant-velocity sample (constant_velocity_sample) it also keeps
// clearance from where the person's velocity takes them.  Measured: 0.54 m
// from the true walker trusting the prediction, 0.67 m hedged at 0.5.
TEST(MptebPlanner, ConstantVelocitySampleHedgesABiasedPrediction) {
  PlanRequest request = HeadOn();
  const PredictedPerson truth = request.people[0];
  for (Eigen::Vector2d& q : request.people[0].samples[0]) q.y() += 1.0;
  double lateral = 0.0;
  double trusting = 0.0;
  double hedged = 0.0;
  MptebPlanner plain(
      Robot(),
      Config(
          "{predicted_human: {constant_velocity_sample: {enabled: false}}}"));
  const PlanResult a = PlanCycles(&plain, request);
  ASSERT_EQ(a.status, PlanStatus::kOk) << a.reason;
  ClosestApproach(a, truth, &lateral, &trusting);
  const int plain_edges = Edges(a, "predicted_human");
  MptebPlanner hedging(
      Robot(), Config("{predicted_human: {constant_velocity_sample: {enabled: "
                      "true, share: 0.5}}}"));
  const PlanResult b = PlanCycles(&hedging, request);
  ASSERT_EQ(b.status, PlanStatus::kOk) << b.reason;
  ClosestApproach(b, truth, &lateral, &hedged);
  EXPECT_GT(hedged, trusting + 0.05)
      << "closest approach to the true walker: trusting " << trusting
      << " m, hedged " << hedged << " m";
  EXPECT_GT(Edges(b, "predicted_human"), plain_edges);
}

TEST(MptebPlanner, LeavesOutPeopleBeyondTheRange) {
  MptebPlanner planner(
      Robot(), Config("{people: {range: 3}, terms: [human_like, "
                      "predicted_human, priority_side, personal_space]}"));
  PlanRequest request = HeadOn();  // the person is 5 m away
  const PlanResult result = planner.Plan(request);
  ASSERT_EQ(result.status, PlanStatus::kOk) << result.reason;
  EXPECT_EQ(planner.scene().people.size(), 0u);
  EXPECT_EQ(planner.terms().size(), 4u);
  EXPECT_EQ(Edges(result, "predicted_human"), 0);
  EXPECT_EQ(Edges(result, "priority_side"), 0);
  EXPECT_EQ(Edges(result, "personal_space"), 0);
}

TEST(MptebPlanner, FollowsTheRobotsOwnPrediction) {
  // The robot's predicted path bends to y = 1; with a strong human-like
  // weight the band follows it, without it the band stays straight.
  PlanRequest request;
  request.goal = {6.0, 0.0, 0.0};
  PredictedPerson robot = Walker(-1, {0.0, 0.0}, {0.8, 0.0});
  for (size_t j = 0; j < robot.times.size(); ++j) {
    robot.samples[0][j].y() = std::min(1.0, 0.5 * robot.times[j]);
  }
  request.robot_prediction = robot;
  MptebPlanner follow(Robot(), Config("{human_like: {weight: 20}}"));
  const PlanResult bent = PlanCycles(&follow, request);
  ASSERT_EQ(bent.status, PlanStatus::kOk) << bent.reason;
  EXPECT_GT(Edges(bent, "human_like"), 0);
  double max_y = 0.0;
  for (const TrajectoryPoint& t : bent.trajectory) max_y = std::max(max_y, t.y);
  EXPECT_GT(max_y, 0.1);  // measured 0.13 after 5 cycles

  MptebPlanner ignore(Robot(),
                      Config("{human_like: {weight: 20, enabled: false}}"));
  const PlanResult straight = PlanCycles(&ignore, request);
  ASSERT_EQ(straight.status, PlanStatus::kOk) << straight.reason;
  EXPECT_EQ(Edges(straight, "human_like"), 0);
  double max_straight = 0.0;
  for (const TrajectoryPoint& t : straight.trajectory) {
    max_straight = std::max(max_straight, std::abs(t.y));
  }
  EXPECT_LT(max_straight, 0.05);
}

TEST(MptebPlanner, WithoutPredictedHumanPeopleBecomeDynamicObstacles) {
  EdgeConfig edges;
  edges.Set("predicted_human", {false, 1.0});
  MptebPlanner planner(Robot(), MptebConfig(), &edges);
  EXPECT_FALSE(planner.keeps_clear_of_people());
  const PlanResult result = planner.Plan(HeadOn());
  ASSERT_EQ(result.status, PlanStatus::kOk) << result.reason;
  EXPECT_EQ(Edges(result, "predicted_human"), 0);
  EXPECT_GT(result.cost_per_edge_type.count("dynamic_obstacle"), 0u);
  // The same with the term switched off in its section, or not listed.
  for (const char* section : {"{predicted_human: {enabled: false}}",
                              "{terms: [human_like, priority_side]}"}) {
    MptebPlanner off(Robot(), Config(section));
    EXPECT_FALSE(off.keeps_clear_of_people()) << section;
    const PlanResult r = off.Plan(HeadOn());
    EXPECT_EQ(Edges(r, "predicted_human"), 0) << section;
    EXPECT_GT(Edges(r, "dynamic_obstacle"), 0) << section;
  }
}

TEST(MptebPlanner, GraphDoesNotGrowOverCycles) {
  MptebConfig single;
  single.base_planner = "teb";
  MptebPlanner planner(Robot(), single);
  PlanRequest request = HeadOn();
  request.people.push_back(Walker(2, {4.0, 1.5}, {-0.5, 0.0}));
  auto* teb = dynamic_cast<TebPlanner*>(planner.base());
  ASSERT_NE(teb, nullptr);
  auto humans = [&] {
    int count = 0;
    for (const auto& v :
         teb->band_optimizer()->mutable_band()->graph()->vertices()) {
      count += dynamic_cast<const VertexHuman*>(v.get()) != nullptr;
    }
    return count;
  };
  planner.Plan(request);
  const int first = humans();
  EXPECT_GT(first, 0);
  for (int i = 0; i < 5; ++i) planner.Plan(request);
  EXPECT_LE(humans(), first + first / 2);
}

TEST(MptebPlanner, StopsWhenAPersonIsOnTheFirstPoses) {
  MptebPlanner planner(Robot(), MptebConfig());
  PlanRequest request;
  request.goal = {6.0, 0.0, 0.0};
  request.people = {Walker(1, {0.35, 0.0}, {0.0, 0.0})};
  const PlanResult result = planner.Plan(request);
  EXPECT_NE(result.status, PlanStatus::kOk);
  EXPECT_EQ(result.v, 0.0);
  EXPECT_EQ(result.omega, 0.0);
}

// A person 1 m ahead walking into the standing robot at 1 m/s: no band is
// clear of them, so without evasion MP-TEB stands; with it (the default)
// it backs off or turns away, keeping more clearance over the next 1.5 s
// than standing.
TEST(MptebPlanner, EvasionStepsOutOfTheWayInsteadOfStanding) {
  PlanRequest request;
  request.goal = {6.0, 0.0, 0.0};
  request.people = {Walker(1, {1.0, 0.0}, {-1.0, 0.0})};
  MptebPlanner plain(Robot(), Config("{evasion: {enabled: false}}"));
  MptebPlanner evading(Robot(), MptebConfig());
  const PlanResult a = plain.Plan(request);
  const PlanResult b = evading.Plan(request);
  EXPECT_EQ(a.v, 0.0);
  EXPECT_EQ(a.omega, 0.0);
  ASSERT_EQ(b.status, PlanStatus::kOk);
  EXPECT_EQ(b.reason.rfind("evading person 1: ", 0), 0u) << b.reason;
  EXPECT_GE(b.v, -Robot().max_vel_x_backwards);
  EXPECT_LE(b.v, Robot().max_vel_x);
  EXPECT_LE(std::abs(b.omega), Robot().max_vel_theta);
  EXPECT_GT(RolloutClearance(request, Robot(), b.v, b.omega, 1.5),
            RolloutClearance(request, Robot(), 0.0, 0.0, 1.5) + 0.05);
}

TEST(MptebPlanner, CommandsAreFiniteAndWithinLimitsInRandomCrowds) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> xy(-1.0, 7.0);
  std::uniform_real_distribution<double> speed(-1.2, 1.2);
  const TebConfig robot = Robot();
  MptebPlanner planner(robot, MptebConfig());
  for (int trial = 0; trial < 30; ++trial) {
    PlanRequest request;
    request.goal = {6.0, 0.0, 0.0};
    for (int i = 0; i < 5; ++i) {
      request.people.push_back(
          Walker(i, {xy(rng), xy(rng) - 3.0}, {speed(rng), speed(rng)}));
    }
    const PlanResult r = planner.Plan(request);
    EXPECT_TRUE(std::isfinite(r.v) && std::isfinite(r.omega));
    EXPECT_LE(r.v, robot.max_vel_x);
    EXPECT_GE(r.v, -robot.max_vel_x_backwards);
    EXPECT_LE(std::abs(r.omega), robot.max_vel_theta);
    EXPECT_NE(r.status, PlanStatus::kFailed) << r.reason;
  }
}

// The least distance between the footprint at the trajectory's first
// feasibility_check_no_poses poses and every predicted sample, as MP-TEB's
// collision check measures it.
double FirstPosesClearance(const std::vector<TrajectoryPoint>& trajectory,
                           const std::vector<PredictedPerson>& people,
                           const TebConfig& teb) {
  const int poses = std::min<int>(std::max(teb.feasibility_check_no_poses, 2),
                                  trajectory.size());
  double clearance = 1e9;
  for (int i = 0; i < poses; ++i) {
    const TrajectoryPoint& t = trajectory[i];
    for (const PredictedPerson& p : people) {
      for (int k = 0; k < std::max(p.NumSamples(), 1); ++k) {
        const Eigen::Vector2d q = p.PositionAt(t.t, k);
        clearance = std::min(clearance,
                             (q - Eigen::Vector2d(t.x, t.y)).norm() - p.radius -
                                 teb.footprint.CircumscribedRadius());
      }
    }
  }
  return clearance;
}

// A person with three predicted futures, as Social GAN gives them: at
// their velocity, and turned 40 degrees to either side.
PredictedPerson Spread(int id, Eigen::Vector2d position,
                       Eigen::Vector2d velocity) {
  PredictedPerson p = Walker(id, position, velocity);
  for (const double turn : {0.7, -0.7}) {
    const Eigen::Vector2d v(
        std::cos(turn) * velocity.x() - std::sin(turn) * velocity.y(),
        std::sin(turn) * velocity.x() + std::cos(turn) * velocity.y());
    std::vector<Eigen::Vector2d> sample;
    for (double t : p.times) sample.push_back(position + v * t);
    p.samples.push_back(sample);
  }
  p.weights = {1.0 / 3, 1.0 / 3, 1.0 / 3};
  return p;
}

// People close in front of a robot already moving, planned three cycles
// warm: where the check of the first poses stops the robot with
// select_clear_of_predictions off, the selection with it on finds another
// band in some scenes, and every band it commands clears every predicted
// sample at the first poses.
TEST(MptebPlanner, SelectionTakesTheNextBandClearOfThePredictions) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> x(0.6, 3.0), y(-2.0, 2.0);
  std::uniform_real_distribution<double> speed(-1.2, 1.2);
  const TebConfig robot = Robot();
  MptebConfig off_config;
  off_config.selection.clear_of_predictions = false;
  MptebConfig on_config;
  on_config.selection.clear_of_predictions = true;
  int stopped = 0, rescued = 0;
  for (int trial = 0; trial < 40; ++trial) {
    PlanRequest request;
    request.goal = {6.0, 0.0, 0.0};
    request.start_v = 0.8;
    for (int i = 0; i < 3; ++i) {
      request.people.push_back(
          Spread(i, {x(rng), y(rng)}, {speed(rng), speed(rng)}));
    }
    MptebPlanner off(robot, off_config);
    MptebPlanner on(robot, on_config);
    const PlanResult a = PlanCycles(&off, request, 3);
    const PlanResult b = PlanCycles(&on, request, 3);
    const bool a_stopped =
        a.status == PlanStatus::kInfeasible &&
        a.reason.find("predicted person") != std::string::npos;
    if (a_stopped) ++stopped;
    if (a_stopped && b.status == PlanStatus::kOk) ++rescued;
    if (b.status == PlanStatus::kOk) {
      EXPECT_GT(FirstPosesClearance(b.trajectory, request.people, robot), 0.0)
          << trial;
    }
  }
  // Measured: 16 of the 40 scenes stopped with it off, 3 of them moving
  // with it on.
  EXPECT_GT(stopped, 0);
  EXPECT_GT(rescued, 0);
}

// In a 2.2 m corridor the priority side asks for what the wall leaves
// beside an oncoming person, and nothing where it leaves nothing.
TEST(MptebPlanner, PriorityMarginWithinWallsLimitsTheTerm) {
  const MptebConfig config =
      Config("{priority_side: {margin_within_walls: true}}");
  auto room_of = [](const MptebPlanner& planner) {
    for (const auto& term : planner.terms()) {
      if (auto* p = dynamic_cast<const PrioritySideTerm*>(term.get())) {
        return p->room();
      }
    }
    return std::vector<std::vector<double>>();
  };
  MptebPlanner planner(Robot(), config);
  PlanRequest request;
  request.goal = {8.0, 0.0, 0.0};
  request.obstacles = {Obstacle::Segment(-10.0, -1.1, 20.0, -1.1),
                       Obstacle::Segment(-10.0, 1.1, 20.0, 1.1)};
  request.people = {Walker(1, {4.0, 0.32}, {-0.8, 0.0})};
  const PlanResult along = planner.Plan(request);
  ASSERT_EQ(room_of(planner).size(), 1u);
  const std::vector<double> room = room_of(planner)[0];
  ASSERT_GT(room.size(), 1u);
  EXPECT_NEAR(room[0], 0.7, 1e-9);
  EXPECT_NEAR(room.back(), 0.7, 1e-9);  // walking along y = 0.32
  EXPECT_GT(Edges(along, "priority_side"), 0);

  // Walking along the robot's wall: no room, no term.
  request.people = {Walker(1, {4.0, -0.5}, {-0.8, 0.0})};
  MptebPlanner hugging(Robot(), config);
  const PlanResult hugged = hugging.Plan(request);
  EXPECT_EQ(room_of(hugging)[0][0], 0.0);
  EXPECT_EQ(Edges(hugged, "priority_side"), 0);
  // Without the option the term is there.
  MptebPlanner plain(Robot(),
                     Config("{priority_side: {margin_within_walls: false}}"));
  const PlanResult full = plain.Plan(request);
  EXPECT_TRUE(room_of(plain).empty());
  EXPECT_GT(Edges(full, "priority_side"), 0);
}

// MP-TEB's time term has its own weight (mpteb.weight_optimaltime), not
// teb's: the same band, planned cold in free space, costs twice as much in
// time with 2 as with 1, whatever teb's weight.
TEST(MptebPlanner, TimeWeightIsMptebsOwn) {
  PlanRequest request;
  request.goal = {5.0, 0.0, 0.0};
  MptebConfig one;
  one.weight_optimaltime = 1.0;
  MptebConfig two;
  two.weight_optimaltime = 2.0;
  TebConfig teb = Robot();
  teb.weight_optimaltime = 7.0;
  MptebPlanner a(teb, one);
  MptebPlanner b(teb, two);
  EXPECT_DOUBLE_EQ(a.teb().weight_optimaltime, 1.0);
  EXPECT_DOUBLE_EQ(b.teb().weight_optimaltime, 2.0);
  EXPECT_DOUBLE_EQ(MptebConfig().weight_optimaltime, 2.0);  // the default
  const PlanResult ra = a.Plan(request);
  const PlanResult rb = b.Plan(request);
  ASSERT_EQ(ra.status, PlanStatus::kOk) << ra.reason;
  ASSERT_EQ(rb.status, PlanStatus::kOk) << rb.reason;
  ASSERT_GT(ra.cost_per_edge_type.count("time_optimal"), 0u);
  ASSERT_GT(rb.cost_per_edge_type.count("time_optimal"), 0u);
  // Nothing but time and kinematics in free space: the band hardly moves
  // with the weight, the cost doubles.
  const double ratio = rb.cost_per_edge_type.at("time_optimal") /
                       ra.cost_per_edge_type.at("time_optimal");
  EXPECT_NEAR(ratio, 2.0, 0.2);
}

TEST(MptebConfig, ReadsTheSectionByMechanism) {
  const MptebConfig defaults;
  EXPECT_EQ(defaults.terms,
            (std::vector<std::string>{"human_like", "predicted_human",
                                      "priority_side"}));
  EXPECT_EQ(defaults.base_planner, "hteb");
  EXPECT_DOUBLE_EQ(defaults.weight_optimaltime, 2.0);
  EXPECT_EQ(defaults.people.samples_per_person, 3);
  EXPECT_FALSE(defaults.class_search.meeting_points.enabled);
  EXPECT_FALSE(defaults.class_search.person_inflation.enabled);
  EXPECT_TRUE(defaults.give_way.enabled);
  EXPECT_FALSE(defaults.give_way.fixed_width.enabled);
  EXPECT_FALSE(defaults.give_way.band_ignores_people);
  EXPECT_TRUE(defaults.selection.clear_of_predictions);
  EXPECT_TRUE(defaults.evasion.enabled);

  const MptebConfig c = Config(
      "{delta_mp: 2, traffic_side: left, weight_optimaltime: 1, people: "
      "{range: 5, horizon: 4, samples_per_person: 2}, class_search: "
      "{meeting_points: {enabled: true, horizon: 5}, person_inflation: "
      "{enabled: true, distance: 0.25}}, give_way: {enabled: false, range: "
      "6, advance: 2.5, passing_distance: 0.6, fixed_width: {enabled: true, "
      "width: 3}, band_ignores_people: true}, selection: "
      "{clear_of_predictions: false}, evasion: {enabled: true, horizon: 2, "
      "margin: 0.2}, terms: [predicted_human, "
      "personal_space], personal_space: {weight: 2}}");
  EXPECT_DOUBLE_EQ(c.delta_mp, 2.0);
  EXPECT_EQ(c.Side(), -1);
  EXPECT_DOUBLE_EQ(c.weight_optimaltime, 1.0);
  EXPECT_DOUBLE_EQ(c.people.range, 5.0);
  EXPECT_DOUBLE_EQ(c.people.horizon, 4.0);
  EXPECT_EQ(c.people.samples_per_person, 2);
  EXPECT_TRUE(c.class_search.meeting_points.enabled);
  EXPECT_DOUBLE_EQ(c.class_search.meeting_points.horizon, 5.0);
  EXPECT_DOUBLE_EQ(c.class_search.person_inflation.distance, 0.25);
  EXPECT_FALSE(c.give_way.enabled);
  EXPECT_DOUBLE_EQ(c.give_way.range, 6.0);
  EXPECT_DOUBLE_EQ(c.give_way.advance, 2.5);
  EXPECT_DOUBLE_EQ(c.give_way.passing_distance, 0.6);
  EXPECT_TRUE(c.give_way.fixed_width.enabled);
  EXPECT_DOUBLE_EQ(c.give_way.fixed_width.width, 3.0);
  EXPECT_TRUE(c.give_way.band_ignores_people);
  EXPECT_FALSE(c.selection.clear_of_predictions);
  EXPECT_TRUE(c.evasion.enabled);
  EXPECT_DOUBLE_EQ(c.evasion.horizon, 2.0);
  EXPECT_DOUBLE_EQ(c.evasion.margin, 0.2);
  EXPECT_EQ(c.terms,
            (std::vector<std::string>{"predicted_human", "personal_space"}));
  const auto terms = c.BuildTerms(nullptr);
  ASSERT_EQ(terms.size(), 2u);
  EXPECT_STREQ(terms[0]->Name(), "predicted_human");
  EXPECT_STREQ(terms[1]->Name(), "personal_space");
  // `edges:` switches a term off with its edge type.
  EdgeConfig edges;
  edges.Set("personal_space", {false, 1.0});
  ASSERT_EQ(c.BuildTerms(&edges).size(), 1u);
}

TEST(MptebConfig, RejectsBadKeysNamingTheKeyAndTheNewName) {
  auto message = [](const std::string& yaml) {
    try {
      ReadPlannerParams(YAML::Load(yaml), "p.yaml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string unknown = message("mpteb: {delta_np: 1.0}\n");
  EXPECT_NE(unknown.find("mpteb.delta_np"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("delta_mp"), std::string::npos) << unknown;
  const std::string zero = message("mpteb: {delta_mp: 0}\n");
  EXPECT_NE(zero.find("mpteb.delta_mp"), std::string::npos) << zero;
  const std::string renamed = message("mpteb: {max_samples: 3}\n");
  EXPECT_NE(renamed.find("mpteb.max_samples"), std::string::npos) << renamed;
  EXPECT_NE(renamed.find("mpteb.people.samples_per_person"), std::string::npos)
      << renamed;
  const std::string factor = message("mpteb: {weight_optimaltime_factor: 2}\n");
  EXPECT_NE(factor.find("mpteb.weight_optimaltime"), std::string::npos)
      << factor;
  const std::string old_give_way = message("mpteb: {give_way: true}\n");
  EXPECT_NE(old_give_way.find("mpteb.give_way"), std::string::npos)
      << old_give_way;
  EXPECT_NE(old_give_way.find("enabled"), std::string::npos) << old_give_way;
  const std::string term = message("mpteb: {terms: [human_lik]}\n");
  EXPECT_NE(term.find("mpteb.terms"), std::string::npos) << term;
  EXPECT_NE(term.find("did you mean 'human_like'"), std::string::npos) << term;
  const std::string twice =
      message("mpteb: {terms: [human_like, human_like]}\n");
  EXPECT_NE(twice.find("listed twice"), std::string::npos) << twice;
  const std::string unlisted =
      message("mpteb: {personal_space: {weight: 1}}\n");
  EXPECT_NE(unlisted.find("mpteb.personal_space"), std::string::npos)
      << unlisted;
  EXPECT_NE(unlisted.find("does not list"), std::string::npos) << unlisted;
  const std::string term_key =
      message("mpteb: {predicted_human: {weigth: 1}}\n");
  EXPECT_NE(term_key.find("mpteb.predicted_human.weigth"), std::string::npos)
      << term_key;
  EXPECT_NE(term_key.find("did you mean 'weight'"), std::string::npos)
      << term_key;
  const std::string order = message(
      "mpteb: {predicted_human: {min_distance: 2.0, inflation_distance: "
      "1.0}}\n");
  EXPECT_NE(order.find("mpteb.predicted_human.inflation_distance"),
            std::string::npos)
      << order;
  const std::string side = message("mpteb: {traffic_side: up}\n");
  EXPECT_NE(side.find("right"), std::string::npos) << side;
  const std::string frame = message("mpteb: {priority_side: {frame: world}}\n");
  EXPECT_NE(frame.find("mpteb.priority_side.frame"), std::string::npos)
      << frame;
  const std::string share = message(
      "mpteb: {predicted_human: {constant_velocity_sample: {share: 1}}}\n");
  EXPECT_NE(share.find("mpteb.predicted_human.constant_velocity_sample.share"),
            std::string::npos)
      << share;
  const std::string edge = message("edges: {priority_sid: {enabled: false}}\n");
  EXPECT_NE(edge.find("did you mean 'priority_side'"), std::string::npos)
      << edge;
  EXPECT_EQ(message("mpteb: {terms: []}\n"), "no error");
}

// Every key of the section is listed with its default, the terms'
// sections included.
TEST(MptebConfig, DescribesEveryKey) {
  const std::vector<OptionDoc> docs = MptebConfig().Describe();
  auto find = [&](const std::string& key) -> const OptionDoc* {
    for (const OptionDoc& d : docs) {
      if (d.key == key) return &d;
    }
    return nullptr;
  };
  ASSERT_NE(find("mpteb.terms"), nullptr);
  EXPECT_EQ(find("mpteb.terms")->default_value,
            "[human_like, predicted_human, priority_side]");
  ASSERT_NE(find("mpteb.people.samples_per_person"), nullptr);
  EXPECT_EQ(find("mpteb.people.samples_per_person")->default_value, "3");
  ASSERT_NE(find("mpteb.predicted_human.weight"), nullptr);
  EXPECT_EQ(find("mpteb.predicted_human.weight")->default_value, "100");
  ASSERT_NE(find("mpteb.personal_space.enabled"), nullptr);
  ASSERT_NE(find("mpteb.give_way.fixed_width.width"), nullptr);
  EXPECT_EQ(find("mpteb.give_way.fixed_width.width")->unit, "m");
  EXPECT_EQ(find("mpteb.max_samples"), nullptr);
  for (const OptionDoc& d : docs) EXPECT_FALSE(d.help.empty()) << d.key;
}

TEST(WithTermSettings, SwitchesAndWeightsTheTerms) {
  const TermRegistry& registry = BuiltinTermRegistry();
  // Weighted: the section merged into mpteb.<name>, the list unchanged.
  const YAML::Node weighted = WithTermSettings(
      YAML::Load("{max_vel_x: 0.5, mpteb: {predicted_human: {min_distance: "
                 "0.4}}}"),
      YAML::Load("{predicted_human: {weight: 42}}"), "terms", registry);
  EXPECT_FALSE(weighted["mpteb"]["terms"]);
  EXPECT_EQ(weighted["max_vel_x"].as<double>(), 0.5);
  EXPECT_EQ(weighted["mpteb"]["predicted_human"]["weight"].as<double>(), 42);
  EXPECT_EQ(weighted["mpteb"]["predicted_human"]["min_distance"].as<double>(),
            0.4);
  const PlannerParams params = ReadPlannerParams(weighted, "terms");
  EXPECT_EQ(params.mpteb.terms, MptebConfig().terms);

  // Switched on: appended to the default list.
  const YAML::Node on = WithTermSettings(
      YAML::Node(), YAML::Load("{personal_space: {enabled: true}}"), "terms",
      registry);
  std::vector<std::string> expected = MptebConfig().terms;
  expected.push_back("personal_space");
  EXPECT_EQ(ReadPlannerParams(on, "terms").mpteb.terms, expected);

  // Switched off: listed ones keep their section with enabled: false, an
  // unlisted one needs nothing.
  const YAML::Node off = WithTermSettings(
      YAML::Load("{mpteb: {terms: [human_like, predicted_human]}}"),
      YAML::Load("{predicted_human: {enabled: false}, priority_side: "
                 "{enabled: false}}"),
      "terms", registry);
  EXPECT_FALSE(off["mpteb"]["priority_side"]);
  const PlannerParams p = ReadPlannerParams(off, "terms");
  ASSERT_EQ(p.mpteb.terms.size(), 2u);
  EXPECT_EQ(p.mpteb.BuildTerms(&p.edges).size(), 1u);  // human_like alone

  // The original is left as it was.
  const YAML::Node original = YAML::Load("{mpteb: {delta_mp: 2}}");
  WithTermSettings(original, YAML::Load("{human_like: {weight: 3}}"), "terms",
                   registry);
  EXPECT_FALSE(original["mpteb"]["human_like"]);
}

TEST(WithTermSettings, UnknownTermsAndBadSectionsAreInputErrors) {
  const TermRegistry& registry = BuiltinTermRegistry();
  try {
    WithTermSettings(YAML::Node(), YAML::Load("{predicted_humans: {}}"),
                     "terms", registry);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "terms: term 'predicted_humans': unknown term (did you mean "
                  "'predicted_human'?)"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(WithTermSettings(YAML::Node(), YAML::Load("{human_like: 3}"),
                                "terms", registry),
               InputError);
  EXPECT_THROW(WithTermSettings(YAML::Node(), YAML::Load("[human_like]"),
                                "terms", registry),
               InputError);
}

}  // namespace
}  // namespace mpteb
