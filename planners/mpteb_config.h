#ifndef MPTEB_PLANNERS_MPTEB_CONFIG_H_
#define MPTEB_PLANNERS_MPTEB_CONFIG_H_

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "framework/edge_config.h"
#include "framework/options.h"
#include "framework/yaml_util.h"
#include "terms/builtin_terms.h"
#include "terms/term_registry.h"

namespace mpteb {

// The MP-TEB planner's parameters, the `mpteb:` section of a parameter file,
// grouped by mechanism:
//
//   mpteb:
//     base_planner: hteb            # the band planner the terms are added to
//     weight_optimaltime: 2         # MP-TEB's own time weight
//     terms: [human_like, predicted_human, priority_side]   # eq. 8's terms
//     delta_mp: 1                   # eq. 8's scale of every term
//     traffic_side: right
//     people: {range: 6, horizon: 6, samples_per_person: 3}
//     predicted_human: {weight: 100, min_distance: 0.5, ...}  # each term's
//     ...                                                     # own section
//     class_search: {meeting_points: {enabled: false, horizon: 6}, ...}
//     give_way: {enabled: true, range: 8, advance: 3, ...}
//     selection: {clear_of_predictions: true}
//
// Every key with its default, unit, range and one line: `mpteb params
// --list --section mpteb` (the table in mpteb_config.cc).  The terms are
// plug-ins (terms/social_term.h) from a TermRegistry, the built-in one by
// default; the measurements behind the defaults are in paper/README.md.
struct MptebConfig {
  // The TEB planner under the terms: "hteb" (homotopy classes, eqs. 3-4)
  // or "teb" (one band; the social terms cannot move it sideways within
  // teb's 4 x 5 iterations, planners/README.md).
  std::string base_planner = "hteb";
  // MP-TEB's bands use this time weight, not the top-level (teb's)
  // weight_optimaltime: the social terms add cost that grows while the
  // robot lingers near people, against which teb's weight makes MP-TEB
  // wait.  2, twice teb's default, was chosen with the other defaults
  // (paper/README.md, "New defaults").
  double weight_optimaltime = 2.0;

  // The social terms of eq. 8 added to every band, in this order, by
  // registry name; each is configured by its own section `<name>: {...}`
  // (enabled, weight, ...).
  std::vector<std::string> terms = {"human_like", "predicted_human",
                                    "priority_side"};
  // Eq. 8's delta_mp: every term's weights are multiplied by it.
  double delta_mp = 1.0;
  // right: the robot keeps right (priority side, giving way).
  std::string traffic_side = "right";

  // Which people, and how much of their predicted future, the terms see.
  struct People {
    double range = 6.0;    // m from the robot now; farther people are left out
    double horizon = 6.0;  // s: terms on band poses up to this time from now
    int samples_per_person = 3;  // each person's first predicted samples
  };
  People people;

  // hteb base: how people shape the homotopy classes.
  struct ClassSearch {
    // The classes go around each person where the robot, following the
    // global plan at max_vel_x, would come closest to the person's mean
    // prediction within `horizon` (FindMeetingPoint), instead of where the
    // person is now.
    struct MeetingPoints {
      bool enabled = false;
      double horizon = 6.0;  // s
    };
    // People are inflated by `distance` in the class search instead of
    // the footprint's radius + min_obstacle_dist (as every obstacle).
    struct PersonInflation {
      bool enabled = false;
      double distance = 0.7;  // m
    };
    MeetingPoints meeting_points;
    PersonInflation person_inflation;
  };
  ClassSearch class_search;

  // Giving way in narrow passages (GiveWay, planners/give_way.h): when a
  // person comes the other way, within `range`, through a passage too
  // narrow for both, the robot drives to a spot `advance` along the plan
  // on its side of the passage and waits there until the person has passed;
  // before a doorway, it waits 1 m short of it, to the side.
  struct GiveWay {
    bool enabled = true;
    double range = 8.0;                // m
    double advance = 3.0;              // m
    double oncoming_angle_deg = 60.0;  // deg
    // The passage is too narrow when narrower than what the robot and the
    // person need to pass each other at min_obstacle_dist from their walls
    // and this far apart (surface to surface).
    double passing_distance = 0.5;  // m
    // Or, enabled: when narrower than `width`.
    struct FixedWidth {
      bool enabled = false;
      double width = 2.5;  // m
    };
    FixedWidth fixed_width;
    // While giving way the band to the spot holds no social terms and its
    // class search no people (the checks against the predictions stay).
    bool band_ignores_people = false;
  };
  GiveWay give_way;

  // When the robot would stand (no collision-free band, or a command
  // without speed) and a person comes closer than contact + `margin`
  // within `horizon` even so, it takes the reachable command that keeps the
  // most clearance instead (Evade, planners/evasion.h).
  struct Evasion {
    bool enabled = true;
    double horizon = 1.5;  // s
    double margin = 0.1;   // m, surface to surface
  };
  Evasion evasion;

  // hteb base: how the band to follow is chosen among the classes.
  struct Selection {
    // A band whose first poses collide with a predicted person counts as
    // colliding, so the next best band is taken, as for a band that hits
    // an obstacle (HomotopyTebPlanner::SetBandCheck); false: it only stops
    // the robot.  Only with a term that keeps clear of people.
    bool clear_of_predictions = true;
  };
  Selection selection;

  // Where `terms` are looked up; must outlive the config.
  const TermRegistry* term_registry = &BuiltinTermRegistry();
  // The sections read for the listed terms, by name; a listed term without
  // one has its defaults.
  std::map<std::string, TermSetting> term_settings;

  // Overrides the keys present in `map` (the `mpteb:` section); InputError
  // for an unknown key (with the nearest known one), a renamed key (with
  // its new name), a term the registry does not know, a section of a term
  // that `terms` does not list, or a value out of range.
  void ApplyYaml(const YamlMap& map);
  // Every key of the section after `prefix`: this config's values as the
  // defaults, then the sections of the registry's terms (the listed ones
  // first) with the terms' own defaults.
  std::vector<OptionDoc> Describe(const std::string& prefix = "mpteb.") const;
  // The listed terms that are enabled (in their section and, when `edges`
  // is given, for their edge type under `edges:`), in order.
  std::vector<std::unique_ptr<SocialTerm>> BuildTerms(
      const EdgeConfig* edges) const;
  // +1 for right-hand traffic, -1 for left.
  int Side() const { return traffic_side == "left" ? -1 : 1; }

  // The options of the section (without `terms` and the term sections,
  // which depend on the registry).
  static const OptionTable<MptebConfig>& Options();
};

}  // namespace mpteb

#endif  // MPTEB_PLANNERS_MPTEB_CONFIG_H_
