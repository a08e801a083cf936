#ifndef MPTEB_PLANNERS_MPTEB_CONFIG_H_
#define MPTEB_PLANNERS_MPTEB_CONFIG_H_

#include <set>
#include <string>

#include "framework/yaml_util.h"

namespace mpteb {

// The MP-TEB planner's own parameters: the social terms of the paper's
// eq. 8, V~(B) = V(B) + delta_mp * (e_hum-like + e_dyn-obs - e_pri), read as
// least-squares terms (see each edge's header), plus mpteb's personal-space
// term.  The TEB part is TebConfig.  In a parameter file they sit under
// `mpteb:`.  Every weight multiplies delta_mp; a weight of 0 leaves its edges
// out of the graph (as does `edges: {<name>: {enabled: false}}`).
struct MptebConfig {
  // Underlying band planner: "hteb" (homotopy classes, the paper's eqs.
  // 3-4, as teb_local_planner's default) or "teb" (one band).  Measured in
  // a scripted head-on encounter (the person does not react): on one band
  // the social terms cannot move the band sideways within teb's 4 x 5
  // iterations (closest approach 0.03 m, the traffic side without effect);
  // with the homotopy classes around the person the priority term picks
  // the side (0.49 m, the side following traffic_side).
  std::string base_planner = "hteb";
  // Scale of every social term (eq. 8).
  double delta_mp = 1.0;

  // Eq. 5, EdgeHumanLike: attraction to the robot's own predicted path.
  double weight_human_like = 0.5;
  double human_like_tolerance = 0.3;  // m, free deviation
  // No attraction to a predicted path shorter than this (m over the
  // prediction's 4.8 s): a robot at rest is predicted to stay put.  Not
  // always by Social GAN: traced in turn_right (seventeenth session), it
  // predicts a robot that has stood at the corner for seconds walking on
  // straight ahead, 1.7-3.6 m, where the route turns; the term then holds
  // the band at the corner (paper/README.md, "Comparing bands on their
  // duration").
  double human_like_min_path = 1.0;

  // EdgePredictedHuman: clearance from each person's predicted positions
  // (eq. 6's intent with time-indexed predictions).  Multiplied by teb's
  // weight_adapt_factor per outer iteration, like obstacles.  Each of a
  // person's samples gets its share of the weight (their weights sum to
  // 1).  Eleventh session, development seeds 101-110 in Table 1's setting
  // (experiments/development/human_weight.yaml): 100 gives multi_persons
  // 0.93 m instead of 0.88 m but corridor 2 successes of 10 instead of 7
  // (70 and 85 already 3 and 2); 150 is worse in both.  paper/README.md,
  // "Why" point 5.  Since the nineteenth session 100, with the other
  // defaults of that session (weight_optimaltime_factor below).
  double weight_predicted_human = 100.0;
  double weight_predicted_human_inflation = 0.5;
  double min_human_dist = 0.5;        // m, robot surface to person surface
  double human_inflation_dist = 1.0;  // m
  // In [0, 1): the share of the predicted-human terms' weight given to one
  // more sample per person, the constant-velocity future (position +
  // velocity * t), beside the predictor's samples (whose shares shrink by
  // the same factor); for people the predictor gave samples.  A hedge
  // against a biased predictor (paper/README.md, "Why" point 5: Social
  // GAN's samples put multi_persons' oncoming person 0.10-0.16 m further
  // from the robot than they walk).  0, the default: the paper's terms.
  // Tenth session, measured on development seeds 101-110 in Table 1's
  // setting (experiments/development/cv_sample.yaml): 0.25 and 0.5 moved
  // multi_persons' distance from 0.88 to 0.89-0.90 m (within the noise;
  // hteb keeps 0.97 on the table's seeds) and corridor from 7 to 6
  // successes, so it stayed off.  Since the nineteenth session 0.5, with
  // the other defaults of that session (weight_optimaltime_factor below).
  double constant_velocity_sample = 0.5;

  // Eq. 7, EdgePrioritySide: keep oncoming people on the non-priority side.
  // The paper gives no weight or range.  Until the eighth session 2 and
  // 4 m (first guesses); since the ninth 10 and 6 m, the best of a grid
  // (weights 2, 5, 10 x ranges 4, 6 m) on development seeds 101-110 in
  // Table 1's setting (Social GAN, simulated perception): corridor 1 -> 7
  // successes of 10, the other five scenarios within their intervals.  On
  // the table's seeds (experiments/ablations/priority_side.yaml): corridor
  // 0 -> 6 of 10, reverse_direction 0.78 -> 0.86 m and multi_persons 0.82 ->
  // 0.85 m, both faster; turn_right 1.4 s slower.  Its cost: with
  // constant-velocity predictions of scripted people multi_persons falls
  // from 6 to 2 successes of 10 (priority_side_cv.yaml).  paper/README.md,
  // "How strongly to keep right".
  double weight_priority_side = 10.0;
  std::string traffic_side = "right";  // right: the robot keeps right
  double priority_margin = 0.8;        // m
  double priority_range = 6.0;         // m
  double priority_oncoming_angle_deg = 60.0;
  // Also on band poses that reverse (PrioritySideParams::while_reversing):
  // in the corridor the bands wait for the person by backing up in the
  // middle, where the forward-only gating leaves the term out.  Fourteenth
  // session, 40 development seeds in Table 1's setting
  // (experiments/development/corridor_mechanisms.yaml): corridor 22 -> 21
  // successes of 40 alone, 24 -> 27 with the walls at 0.25 m; one
  // multi_persons collision.  Off.
  bool priority_while_reversing = false;
  // What the priority side's lateral offset is measured across: "robot",
  // the band pose's heading (the paper's eq. 7), or "person", the reverse
  // of the person's predicted walking direction at that time
  // (PrioritySideParams::frame_heading), so that turning toward the wall
  // does not satisfy the term.  Same runs: corridor 22 -> 3 successes of
  // 40 (the band, which moves sideways only by turning, loses the term's
  // pull on its heading), multi_persons 0.874 -> 0.850 m.  "robot".
  std::string priority_frame = "robot";
  // The margin the priority side asks of each pose, limited to the room
  // the walls leave beside the person: the largest lateral offset (in 0.05
  // m steps, up to priority_margin) at which the robot, on its priority
  // side of the person (across the person's walking direction), keeps
  // min_obstacle_dist from every static obstacle; no term where there is
  // less than 0.05 m.  Without it the term asks for 0.8 m where the
  // passage leaves less, and the band can only meet it by waiting until
  // the person is out of the passage (turn_right's tail, eighteenth
  // session; paper/README.md).  Measured on the 40 development seeds
  // (experiments/development/priority_walls.yaml): turn_right 0.4 s
  // faster (paired interval [-1.2, +0.5]) and 1.5 cm closer, the open
  // scenes the same, and the corridor 1 success of 40 instead of 22 (with
  // giving way 40 of 40 either way, 2 cm closer): there the term, at
  // 0.7 m or less instead of 0.8, no longer moves the robot over in time.
  // Off until the eighteenth session; on since the nineteenth, with
  // giving way (weight_optimaltime_factor below).
  bool priority_margin_within_walls = true;

  // EdgePersonalSpace (beyond the paper): asymmetric Gaussian proxemics.
  // Off by default, so that `mpteb` is the paper's eq. 8; measured on
  // multi_persons (seed 1, weight 1): +6.9 s to the goal and 0.12 m less
  // minimum distance, the band dawdling in the Gaussian's tail.
  double weight_personal_space = 0.0;
  double personal_space_sigma_front = 1.2;  // m
  double personal_space_sigma_rear = 0.6;   // m
  double personal_space_sigma_side = 0.6;   // m

  // People farther than this from the robot now are left out.
  double people_range = 6.0;  // m
  // Social edges only on band poses up to this time from now.
  double social_horizon = 6.0;  // s
  // At most this many of each person's predicted samples (the first ones).
  int max_samples = 3;
  // hteb base, > 0: the homotopy classes go around each person where the
  // robot, following the global plan at max_vel_x, would come closest to
  // the person's mean prediction within this many seconds
  // (FindMeetingPoint), instead of around where the person is now (0, the
  // default).  Beyond the paper (ninth session), and off: on development
  // seeds 101-106 it gave more distance in Table 1's setting, on the table's
  // seeds a few centimetres (paper/README.md), and with constant-velocity
  // predictions of people who do not react it made head-on encounters
  // worse (reverse_direction, seeds 101-110: 0.16 -> 0.04 m): the detour
  // around the full inflation at the meeting point is so sharp that the
  // band slows down, the meeting point comes nearer and the detour gets
  // sharper still, until the robot stands in the person's way.
  double class_meeting_horizon = 0.0;  // s
  // hteb base, >= 0: people are inflated by this much (m) in the class
  // search instead of the footprint's radius + min_obstacle_dist;
  // negative (the default): as every obstacle.  For experiments that
  // change the walls' clearance alone: with min_obstacle_dist 0.25 the
  // people shrink in the class search too, and multi_persons fell from
  // 0.874 to 0.838 m (2 collisions in 40 seeds); 0.7 (Table 1's 0.2 +
  // 0.5) restores it (corridor_mechanisms.yaml).
  double class_person_inflation = -1.0;  // m
  // Give way in narrow passages (GiveWay, planners/give_way.h; beyond the
  // paper's planner, after its rule for corridors): when a person comes
  // the other way, within give_way_range, through a passage narrower
  // than give_way_width, the robot drives to a spot give_way_advance
  // along the plan on its priority side (traffic_side, min_obstacle_dist
  // from the walls) and waits there until the person has passed.  Width
  // < 0: per person, what the robot and the person need to pass at
  // min_obstacle_dist from their walls and min_human_dist apart.
  // Fifteenth session, 40 development seeds in Table 1's setting
  // (experiments/development/give_way.yaml): corridor 22 -> 28, 38, 40 and
  // 39 successes of 40 with the spot 1, 2, 3 and 4 m ahead (at 1 m the
  // robot, still moving, cannot get 0.4 m sideways in time and backs up
  // in the middle), turn_right 0.978 -> 0.99-1.02 m and faster; the open
  // scenes unchanged, bit for bit.  The advance is 3 m, the best of these.
  // Off until the eighteenth session; on since the nineteenth
  // (weight_optimaltime_factor below).
  bool give_way = true;
  double give_way_range = 8.0;    // m
  double give_way_width = -1.0;   // m
  double give_way_advance = 3.0;  // m
  // While giving way, the band to the spot holds no social terms and its
  // class search no people (the collision check of its first poses
  // against the predictions stays).  Traced on the table's seed 2: the
  // clearance from the approaching predictions, which the passage cannot
  // give anywhere, backs the band away from its spot, and the person
  // walks into the robot 0.17 m short of it.  With this on: the table's
  // corridor seeds 10 of 10 instead of 9, the development seeds 40 of 40
  // either way (0.554 m instead of 0.575 m, 18.3 s instead of 17.2 s).
  // Off: found on a test seed, and no better on the development seeds.
  bool give_way_band_ignores_people = false;

  // With the hteb base: hteb's selection counts a band whose first poses
  // collide with a predicted person (the check that otherwise stops the
  // robot, kInfeasible) as colliding, so the next best band is taken
  // instead, as for a band that collides with an obstacle
  // (HomotopyTebPlanner::SetBandCheck).  Off: the bands are selected on
  // obstacles alone and the check only stops the robot.  Eighteenth
  // session: on Table 1's seeds it removes the one collision
  // (multi_persons seed 7, where the check stopped the robot 14 times in
  // the crossing person's way); on the 40 development seeds of the four
  // paper scenes it changes nothing measurable (the same successes, every
  // paired mean within 1 cm and 0.3 s;
  // experiments/development/select_clear.yaml), and in the crowds
  // (select_clear_other_scenes.yaml, select_clear_crowds.yaml; 60 seeds)
  // crowd_5 succeeds in 16 instead of 20 (a band that drives backwards to
  // the goal for 35 s, seed 107, is clear of the predictions where the
  // others are not).  Off until the eighteenth session (found on a test
  // seed, and no better on the development seeds); on since the
  // nineteenth (weight_optimaltime_factor below).
  bool select_clear_of_predictions = true;

  // MP-TEB's time weight is teb's weight_optimaltime times this.  The
  // social terms (eq. 8) add cost that grows while the robot lingers near
  // people and, with the predictions' spread, when it passes them; against
  // them teb's time weight, which was set for a band of obstacle and
  // kinematic terms alone, makes MP-TEB wait.  1: teb's weight.
  // Nineteenth session: chosen together with give_way,
  // select_clear_of_predictions, priority_margin_within_walls,
  // weight_predicted_human 100 and constant_velocity_sample 0.5 (all
  // options, each measured alone before) on the 40 development seeds in
  // Table 1's setting (experiments/development/defaults.yaml,
  // paper/README.md, "New defaults"): one of the two combinations of ten
  // that meet the goal there against teb at its defaults (the
  // other, with the factor 3, keeps less distance than hteb in
  // turn_right); against teb at weight 2 as well, MP-TEB is 0.3-0.4 s
  // slower in multi_persons and turn_right.
  double weight_optimaltime_factor = 2.0;

  // Overrides the fields named in `map` (the `mpteb:` section); InputError
  // for an unknown key (with the nearest known one) or a value out of range.
  void ApplyYaml(const YamlMap& map);
  static std::set<std::string> KnownKeys();
  // +1 for right-hand traffic, -1 for left.
  int Side() const { return traffic_side == "left" ? -1 : 1; }
};

}  // namespace mpteb

#endif  // MPTEB_PLANNERS_MPTEB_CONFIG_H_
