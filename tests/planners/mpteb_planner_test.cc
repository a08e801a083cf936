#include "planners/mpteb_planner.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "edges/builtin_edges.h"
#include "edges/edge_priority_side.h"
#include "framework/input_error.h"
#include "gtest/gtest.h"
#include "planners/homotopy_planner.h"
#include "planners/planner_factory.h"
#include "planners/teb_planner.h"
#include "tests/planners/test_people.h"
#include "vertices/vertex_human.h"

namespace mpteb {
namespace {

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
      *lateral = std::cos(t.theta) * (q.y() - t.y) -
                 std::sin(t.theta) * (q.x() - t.x);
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
  EXPECT_GT(planner.last_counts().priority_side, 0);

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
// the eighth session's priority weight 2 and range 4 m; the band's lateral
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
  MptebConfig trusting_config;
  trusting_config.constant_velocity_sample = 0.0;
  MptebPlanner plain(Robot(), trusting_config);
  const PlanResult a = PlanCycles(&plain, request);
  ASSERT_EQ(a.status, PlanStatus::kOk) << a.reason;
  ClosestApproach(a, truth, &lateral, &trusting);
  const int plain_edges = plain.last_counts().predicted_human;
  MptebConfig config;
  config.constant_velocity_sample = 0.5;
  MptebPlanner hedging(Robot(), config);
  const PlanResult b = PlanCycles(&hedging, request);
  ASSERT_EQ(b.status, PlanStatus::kOk) << b.reason;
  ClosestApproach(b, truth, &lateral, &hedged);
  EXPECT_GT(hedged, trusting + 0.05)
      << "closest approach to the true walker: trusting " << trusting
      << " m, hedged " << hedged << " m";
  EXPECT_GT(hedging.last_counts().predicted_human, plain_edges);
}

TEST(MptebPlanner, LeavesOutPeopleBeyondTheRange) {
  MptebConfig config;
  config.people_range = 3.0;
  MptebPlanner planner(Robot(), config);
  PlanRequest request = HeadOn();  // the person is 5 m away
  const PlanResult result = planner.Plan(request);
  ASSERT_EQ(result.status, PlanStatus::kOk) << result.reason;
  EXPECT_EQ(planner.context().people.size(), 0u);
  EXPECT_EQ(planner.last_counts().predicted_human, 0);
  EXPECT_EQ(planner.last_counts().priority_side, 0);
  EXPECT_EQ(planner.last_counts().personal_space, 0);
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
  MptebConfig config;
  config.weight_human_like = 20.0;
  MptebPlanner follow(Robot(), config);
  const PlanResult bent = PlanCycles(&follow, request);
  ASSERT_EQ(bent.status, PlanStatus::kOk) << bent.reason;
  EXPECT_GT(follow.last_counts().human_like, 0);
  double max_y = 0.0;
  for (const TrajectoryPoint& t : bent.trajectory) max_y = std::max(max_y, t.y);
  EXPECT_GT(max_y, 0.1);  // measured 0.13 after 5 cycles

  config.weight_human_like = 0.0;
  MptebPlanner ignore(Robot(), config);
  const PlanResult straight = PlanCycles(&ignore, request);
  ASSERT_EQ(straight.status, PlanStatus::kOk) << straight.reason;
  EXPECT_EQ(ignore.last_counts().human_like, 0);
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
  const PlanResult result = planner.Plan(HeadOn());
  ASSERT_EQ(result.status, PlanStatus::kOk) << result.reason;
  EXPECT_EQ(planner.last_counts().predicted_human, 0);
  EXPECT_GT(result.cost_per_edge_type.count("dynamic_obstacle"), 0u);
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
  off_config.select_clear_of_predictions = false;
  MptebConfig on_config;
  on_config.select_clear_of_predictions = true;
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

// The priority-side edges AddSocialEdges puts on `band` for a person 3 m
// ahead walking at the robot, and their summed squared error.
SocialEdgeCounts PrioritySideOn(TimedElasticBand* band,
                                const MptebConfig& mpteb, double* cost) {
  const TebConfig teb = Robot();
  SocialContext context;
  context.teb = &teb;
  context.mpteb = &mpteb;
  context.people = {Walker(1, {3.0, 0.1}, {-0.8, 0.0})};
  band->graph()->ClearEdges();
  const SocialEdgeCounts counts = AddSocialEdges(context, band, 1.0);
  *cost = 0.0;
  for (const auto& edge : band->graph()->edges()) {
    if (std::string(edge->Name()) != EdgePrioritySide::kName) continue;
    for (double e : edge->ComputeError()) *cost += e * e;
  }
  return counts;
}

TEST(MptebPlanner, PriorityWhileReversingGatesBackingPoses) {
  // A band that backs away from the person, facing them.
  TimedElasticBand band;
  band.InitStraight({0, 0, 0}, {-2, 0, 0}, 0.2, 6, true);
  ASSERT_NEAR(band.pose(2)->theta(), 0.0, 1e-12);
  MptebConfig config;
  double cost = 0.0;
  EXPECT_EQ(PrioritySideOn(&band, config, &cost).priority_side, 0);
  config.priority_while_reversing = true;
  EXPECT_GT(PrioritySideOn(&band, config, &cost).priority_side, 0);
  EXPECT_GT(cost, 0.0);
}

TEST(MptebPlanner, PriorityFrameOfThePersonIgnoresTheBandsHeadings) {
  TimedElasticBand band;
  band.InitStraight({0, 0, 0}, {2, 0, 0}, 0.5, 6, false);
  MptebConfig robot_frame;
  MptebConfig person_frame;
  person_frame.priority_frame = "person";
  double robot_cost = 0.0, person_cost = 0.0;
  const int edges =
      PrioritySideOn(&band, robot_frame, &robot_cost).priority_side;
  ASSERT_GT(edges, 0);
  EXPECT_EQ(PrioritySideOn(&band, person_frame, &person_cost).priority_side,
            edges);
  // Facing the person head-on the two frames agree.
  EXPECT_NEAR(person_cost, robot_cost, 1e-12);
  // Turned 0.3 rad to the right, the robot frame sees the person further to
  // the left (cheaper); across the person's walking direction nothing moved.
  for (int i = 1; i + 1 < band.NumPoses(); ++i) {
    band.pose(i)->Set(band.pose(i)->x(), band.pose(i)->y(), -0.3);
  }
  double turned_robot = 0.0, turned_person = 0.0;
  PrioritySideOn(&band, robot_frame, &turned_robot);
  PrioritySideOn(&band, person_frame, &turned_person);
  EXPECT_LT(turned_robot, robot_cost - 0.1);
  EXPECT_NEAR(turned_person, person_cost, 1e-12);
}

TEST(PriorityRoom, IsTheOffsetTheWallLeavesUpToTheMargin) {
  TebConfig teb = Robot();  // a 0.2 m disc, min_obstacle_dist 0.5
  const Eigen::Vector2d down(0.0, -1.0);
  const Obstacles wall = {Obstacle::Segment(-10.0, -1.1, 10.0, -1.1)};
  // Centre at y >= -1.1 + 0.2 + 0.5 = -0.4, from a person at y = 0.32: 0.72
  // m, in 0.05 m steps 0.7.
  EXPECT_NEAR(PriorityRoom({0.0, 0.32}, down, 0.0, 0.8, wall, teb), 0.7, 1e-9);
  EXPECT_NEAR(PriorityRoom({0.0, 0.32}, down, 0.0, 0.5, wall, teb), 0.5, 1e-9);
  EXPECT_NEAR(PriorityRoom({0.0, 0.32}, down, 0.0, 0.8, {}, teb), 0.8, 1e-9);
  // Away from the wall the room is the margin.
  EXPECT_NEAR(PriorityRoom({0.0, 0.32}, -down, 0.0, 0.8, wall, teb), 0.8, 1e-9);
  // A person walking along the wall leaves none.
  EXPECT_EQ(PriorityRoom({0.0, -0.5}, down, 0.0, 0.8, wall, teb), 0.0);
  // Moving obstacles do not count.
  Obstacles moving = {Obstacle::Circle(0.0, -0.2, 0.3)};
  moving[0].velocity = {1.0, 0.0};
  EXPECT_NEAR(PriorityRoom({0.0, 0.32}, down, 0.0, 0.8, moving, teb), 0.8,
              1e-9);
}

// In a 2.2 m corridor the priority side asks for what the wall leaves
// beside an oncoming person, and nothing where it leaves nothing.
TEST(MptebPlanner, PriorityMarginWithinWallsLimitsTheTerm) {
  MptebConfig config;
  config.priority_margin_within_walls = true;
  MptebPlanner planner(Robot(), config);
  PlanRequest request;
  request.goal = {8.0, 0.0, 0.0};
  request.obstacles = {Obstacle::Segment(-10.0, -1.1, 20.0, -1.1),
                       Obstacle::Segment(-10.0, 1.1, 20.0, 1.1)};
  request.people = {Walker(1, {4.0, 0.32}, {-0.8, 0.0})};
  planner.Plan(request);
  ASSERT_EQ(planner.context().priority_room.size(), 1u);
  const std::vector<double>& room = planner.context().priority_room[0];
  ASSERT_GT(room.size(), 1u);
  EXPECT_NEAR(room[0], 0.7, 1e-9);
  EXPECT_NEAR(room.back(), 0.7, 1e-9);  // walking along y = 0.32
  EXPECT_GT(planner.last_counts().priority_side, 0);

  // Walking along the robot's wall: no room, no term.
  request.people = {Walker(1, {4.0, -0.5}, {-0.8, 0.0})};
  MptebPlanner hugging(Robot(), config);
  hugging.Plan(request);
  EXPECT_EQ(hugging.context().priority_room[0][0], 0.0);
  EXPECT_EQ(hugging.last_counts().priority_side, 0);
  // Without the option the term is there.
  MptebConfig without;
  without.priority_margin_within_walls = false;
  MptebPlanner plain(Robot(), without);
  plain.Plan(request);
  EXPECT_TRUE(plain.context().priority_room.empty());
  EXPECT_GT(plain.last_counts().priority_side, 0);
}

// MP-TEB's time term is teb's weight_optimaltime times
// weight_optimaltime_factor: the same band, planned cold in free space,
// costs twice as much in time with the factor 2 as with 1.
TEST(MptebPlanner, TimeWeightIsTebsTimesTheFactor) {
  PlanRequest request;
  request.goal = {5.0, 0.0, 0.0};
  MptebConfig one;
  one.weight_optimaltime_factor = 1.0;
  MptebConfig two;
  two.weight_optimaltime_factor = 2.0;
  const TebConfig teb = Robot();
  MptebPlanner a(teb, one);
  MptebPlanner b(teb, two);
  EXPECT_DOUBLE_EQ(a.context().teb->weight_optimaltime, teb.weight_optimaltime);
  EXPECT_DOUBLE_EQ(b.context().teb->weight_optimaltime,
                   2.0 * teb.weight_optimaltime);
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

TEST(MptebConfig, ReadsTheMptebSectionAndRejectsBadKeys) {
  const PlannerParams params = ReadPlannerParams(
      YAML::Load("mpteb: {delta_mp: 2.0, traffic_side: left}\n"), "p.yaml");
  EXPECT_DOUBLE_EQ(params.mpteb.delta_mp, 2.0);
  EXPECT_EQ(params.mpteb.Side(), -1);
  EXPECT_DOUBLE_EQ(params.mpteb.class_meeting_horizon, 0.0);  // default
  EXPECT_DOUBLE_EQ(params.mpteb.constant_velocity_sample, 0.5);   // default
  EXPECT_DOUBLE_EQ(params.mpteb.weight_predicted_human, 100.0);   // default
  EXPECT_DOUBLE_EQ(params.mpteb.weight_optimaltime_factor, 2.0);  // default
  EXPECT_DOUBLE_EQ(
      ReadPlannerParams(YAML::Load("mpteb: {weight_optimaltime_factor: 1}\n"),
                        "p.yaml")
          .mpteb.weight_optimaltime_factor,
      1.0);
  EXPECT_DOUBLE_EQ(
      ReadPlannerParams(YAML::Load("mpteb: {constant_velocity_sample: 0.3}\n"),
                        "p.yaml")
          .mpteb.constant_velocity_sample,
      0.3);
  EXPECT_DOUBLE_EQ(
      ReadPlannerParams(YAML::Load("mpteb: {class_meeting_horizon: 6}\n"),
                        "p.yaml")
          .mpteb.class_meeting_horizon,
      6.0);
  EXPECT_FALSE(params.mpteb.priority_while_reversing);          // default
  EXPECT_EQ(params.mpteb.priority_frame, "robot");              // default
  EXPECT_DOUBLE_EQ(params.mpteb.class_person_inflation, -1.0);  // default
  const PlannerParams options = ReadPlannerParams(
      YAML::Load("mpteb: {priority_while_reversing: true, priority_frame: "
                 "person, class_person_inflation: 0.25}\n"),
      "p.yaml");
  EXPECT_TRUE(options.mpteb.priority_while_reversing);
  EXPECT_EQ(options.mpteb.priority_frame, "person");
  EXPECT_DOUBLE_EQ(options.mpteb.class_person_inflation, 0.25);
  EXPECT_TRUE(params.mpteb.give_way);  // default
  const PlannerParams give_way =
      ReadPlannerParams(YAML::Load("mpteb: {give_way: true, give_way_range: 6, "
                                   "give_way_width: 3, give_way_advance: 2.5, "
                                   "give_way_band_ignores_people: true}\n"),
                        "p.yaml");
  EXPECT_TRUE(give_way.mpteb.give_way);
  EXPECT_TRUE(give_way.mpteb.give_way_band_ignores_people);
  EXPECT_FALSE(params.mpteb.give_way_band_ignores_people);  // default
  EXPECT_TRUE(params.mpteb.select_clear_of_predictions);    // default
  EXPECT_TRUE(params.mpteb.priority_margin_within_walls);   // default
  EXPECT_FALSE(ReadPlannerParams(
                   YAML::Load("mpteb: {priority_margin_within_walls: false}\n"),
                   "p.yaml")
                   .mpteb.priority_margin_within_walls);
  EXPECT_FALSE(
      ReadPlannerParams(
          YAML::Load("mpteb: {select_clear_of_predictions: false}\n"), "p.yaml")
          .mpteb.select_clear_of_predictions);
  EXPECT_DOUBLE_EQ(give_way.mpteb.give_way_range, 6.0);
  EXPECT_DOUBLE_EQ(give_way.mpteb.give_way_width, 3.0);
  EXPECT_DOUBLE_EQ(give_way.mpteb.give_way_advance, 2.5);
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
  const std::string range = message("mpteb: {delta_mp: -1.0}\n");
  EXPECT_NE(range.find("mpteb.delta_mp"), std::string::npos) << range;
  const std::string horizon = message("mpteb: {class_meeting_horizon: -1}\n");
  EXPECT_NE(horizon.find("mpteb.class_meeting_horizon"), std::string::npos)
      << horizon;
  const std::string share = message("mpteb: {constant_velocity_sample: 1}\n");
  EXPECT_NE(share.find("mpteb.constant_velocity_sample"), std::string::npos)
      << share;
  const std::string frame = message("mpteb: {priority_frame: world}\n");
  EXPECT_NE(frame.find("priority_frame"), std::string::npos) << frame;
  EXPECT_NE(frame.find("person"), std::string::npos) << frame;
  const std::string reversing =
      message("mpteb: {priority_while_reversing: 3}\n");
  EXPECT_NE(reversing.find("priority_while_reversing"), std::string::npos)
      << reversing;
  const std::string inflation =
      message("mpteb: {class_person_inflation: -2}\n");
  EXPECT_NE(inflation.find("class_person_inflation"), std::string::npos)
      << inflation;
  const std::string advance = message("mpteb: {give_way_advance: -1}\n");
  EXPECT_NE(advance.find("mpteb.give_way_advance"), std::string::npos)
      << advance;
  const std::string factor =
      message("mpteb: {weight_optimaltime_factor: -1}\n");
  EXPECT_NE(factor.find("mpteb.weight_optimaltime_factor"), std::string::npos)
      << factor;
  const std::string maybe = message("mpteb: {give_way: maybe}\n");
  EXPECT_NE(maybe.find("give_way"), std::string::npos) << maybe;
  const std::string side = message("mpteb: {traffic_side: up}\n");
  EXPECT_NE(side.find("right"), std::string::npos) << side;
  const std::string order =
      message("mpteb: {min_human_dist: 2.0, human_inflation_dist: 1.0}\n");
  EXPECT_NE(order.find("human_inflation_dist"), std::string::npos) << order;
}

}  // namespace
}  // namespace mpteb
