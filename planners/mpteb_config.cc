#include "planners/mpteb_config.h"

#include <algorithm>
#include <set>
#include <utility>

#include "glog/logging.h"

namespace mpteb {
namespace {

using ClassSearch = MptebConfig::ClassSearch;
using GiveWay = MptebConfig::GiveWay;

constexpr char kTermsKey[] = "terms";

const OptionTable<MptebConfig::People>& PeopleOptions() {
  using P = MptebConfig::People;
  static const auto* const table =
      &(*new OptionTable<P>())
           .Double("range", &P::range, "m", 0.0, 1e9,
                   "people farther than this from the robot are left out")
           .Double("horizon", &P::horizon, "s", 0.0, 1e9,
                   "terms on band poses up to this time from now")
           .Int("samples_per_person", &P::samples_per_person, "", 1, 100,
                "each person's first this many predicted samples are used");
  return *table;
}

const OptionTable<ClassSearch>& ClassSearchOptions() {
  using M = ClassSearch::MeetingPoints;
  using I = ClassSearch::PersonInflation;
  static const auto* const meeting =
      &(*new OptionTable<M>())
           .Bool("enabled", &M::enabled,
                 "classes around where the robot would meet each person, not "
                 "where they are now")
           .Double("horizon", &M::horizon, "s", 1e-3, 60.0,
                   "how far ahead the meeting point is looked for");
  static const auto* const inflation =
      &(*new OptionTable<I>())
           .Bool("enabled", &I::enabled,
                 "people inflated by `distance` in the class search, not by "
                 "the footprint radius + min_obstacle_dist")
           .Double("distance", &I::distance, "m", 0.0, 100.0,
                   "the people's inflation in the class search");
  static const auto* const table =
      &(*new OptionTable<ClassSearch>())
           .Group("meeting_points", &ClassSearch::meeting_points, meeting)
           .Group("person_inflation", &ClassSearch::person_inflation,
                  inflation);
  return *table;
}

const OptionTable<GiveWay>& GiveWayOptions() {
  using W = GiveWay::FixedWidth;
  static const auto* const width =
      &(*new OptionTable<W>())
           .Bool("enabled", &W::enabled,
                 "a fixed width instead of what the robot and the person need")
           .Double("width", &W::width, "m", 0.0, 100.0,
                   "passages narrower than this are too narrow");
  static const auto* const table =
      &(*new OptionTable<GiveWay>())
           .Bool("enabled", &GiveWay::enabled,
                 "give way to oncoming people in narrow passages")
           .Double("range", &GiveWay::range, "m", 0.0, 1000.0,
                   "people farther than this do not trigger it")
           .Double("advance", &GiveWay::advance, "m", 0.0, 100.0,
                   "the spot to wait at lies up to this far along the plan")
           .Double("oncoming_angle_deg", &GiveWay::oncoming_angle_deg, "deg",
                   0.0, 180.0,
                   "half-angle around head-on in which a person is oncoming")
           .Double("passing_distance", &GiveWay::passing_distance, "m", 0.0,
                   100.0,
                   "robot and person pass this far apart (for the width "
                   "they need)")
           .Group("fixed_width", &GiveWay::fixed_width, width)
           .Bool("band_ignores_people", &GiveWay::band_ignores_people,
                 "the band to the spot holds no social terms");
  return *table;
}

const OptionTable<MptebConfig::Selection>& SelectionOptions() {
  using S = MptebConfig::Selection;
  static const auto* const table =
      &(*new OptionTable<S>())
           .Bool("clear_of_predictions", &S::clear_of_predictions,
                 "hteb base: a band whose first poses hit a prediction loses "
                 "the selection");
  return *table;
}

const OptionTable<MptebConfig::Evasion>& EvasionOptions() {
  using E = MptebConfig::Evasion;
  static const auto* const table =
      &(*new OptionTable<E>())
           .Bool("enabled", &E::enabled,
                 "step out of the way of a person who would walk into the "
                 "standing robot")
           .Double("horizon", &E::horizon, "s", 0.1, 10.0,
                   "how far ahead the rollouts look")
           .Double("margin", &E::margin, "m", 0.0, 10.0,
                   "standing is kept while it stays this far from everyone");
  return *table;
}

// Where the keys of the flat `mpteb:` section of 2026-12-22 went.
const std::vector<std::pair<const char*, const char*>>& RenamedKeys() {
  static const auto* const renamed =
      new std::vector<std::pair<const char*, const char*>>{
          {"weight_human_like", "mpteb.human_like.weight"},
          {"human_like_tolerance", "mpteb.human_like.tolerance"},
          {"human_like_min_path", "mpteb.human_like.min_path"},
          {"weight_predicted_human", "mpteb.predicted_human.weight"},
          {"weight_predicted_human_inflation",
           "mpteb.predicted_human.weight_inflation"},
          {"min_human_dist",
           "mpteb.predicted_human.min_distance (and "
           "mpteb.give_way.passing_distance for giving way)"},
          {"human_inflation_dist", "mpteb.predicted_human.inflation_distance"},
          {"constant_velocity_sample",
           "mpteb.predicted_human.constant_velocity_sample: {enabled: true, "
           "share: ...}"},
          {"weight_priority_side", "mpteb.priority_side.weight"},
          {"priority_margin", "mpteb.priority_side.margin"},
          {"priority_range", "mpteb.priority_side.range"},
          {"priority_oncoming_angle_deg",
           "mpteb.priority_side.oncoming_angle_deg (and "
           "mpteb.give_way.oncoming_angle_deg for giving way)"},
          {"priority_while_reversing", "mpteb.priority_side.while_reversing"},
          {"priority_frame", "mpteb.priority_side.frame"},
          {"priority_margin_within_walls",
           "mpteb.priority_side.margin_within_walls"},
          {"weight_personal_space",
           "mpteb.personal_space.weight, with personal_space listed in "
           "mpteb.terms"},
          {"personal_space_sigma_front", "mpteb.personal_space.sigma_front"},
          {"personal_space_sigma_rear", "mpteb.personal_space.sigma_rear"},
          {"personal_space_sigma_side", "mpteb.personal_space.sigma_side"},
          {"people_range", "mpteb.people.range"},
          {"social_horizon", "mpteb.people.horizon"},
          {"max_samples", "mpteb.people.samples_per_person"},
          {"class_meeting_horizon",
           "mpteb.class_search.meeting_points: {enabled: true, horizon: ...}"},
          {"class_person_inflation",
           "mpteb.class_search.person_inflation: {enabled: true, distance: "
           "...}"},
          {"give_way_range", "mpteb.give_way.range"},
          {"give_way_width",
           "mpteb.give_way.fixed_width: {enabled: true, width: ...}"},
          {"give_way_advance", "mpteb.give_way.advance"},
          {"give_way_band_ignores_people",
           "mpteb.give_way.band_ignores_people"},
          {"select_clear_of_predictions",
           "mpteb.selection.clear_of_predictions"},
          {"weight_optimaltime_factor",
           "mpteb.weight_optimaltime (MP-TEB's time weight itself, not a "
           "factor of teb's)"},
      };
  return *renamed;
}

}  // namespace

const OptionTable<MptebConfig>& MptebConfig::Options() {
  static const OptionTable<MptebConfig>* const table = [] {
    auto* t = new OptionTable<MptebConfig>();
    t->Enum("base_planner", &MptebConfig::base_planner, {"teb", "hteb"},
            "the TEB planner the terms are added to")
        .Double("weight_optimaltime", &MptebConfig::weight_optimaltime, "", 0.0,
                1e6,
                "MP-TEB's time weight (its bands use it instead of the "
                "top-level weight_optimaltime; 2 = twice teb's default)")
        .Positive("delta_mp", &MptebConfig::delta_mp, "", 1e6,
                  "eq. 8's scale of every term's weights")
        .Enum("traffic_side", &MptebConfig::traffic_side, {"right", "left"},
              "the side the robot keeps (priority side, giving way)")
        .Group("people", &MptebConfig::people, &PeopleOptions())
        .Group("class_search", &MptebConfig::class_search,
               &ClassSearchOptions())
        .Group("give_way", &MptebConfig::give_way, &GiveWayOptions())
        .Group("evasion", &MptebConfig::evasion, &EvasionOptions())
        .Group("selection", &MptebConfig::selection, &SelectionOptions());
    for (const auto& [old_key, instead] : RenamedKeys()) {
      t->Renamed(old_key, instead);
    }
    return t;
  }();
  return *table;
}

void MptebConfig::ApplyYaml(const YamlMap& map) {
  CHECK(term_registry != nullptr);
  const std::vector<std::string> names = term_registry->Names();
  std::set<std::string> extra(names.begin(), names.end());
  for (const std::string& key : Options().Keys()) {
    CHECK(extra.count(key) == 0)
        << "term '" << key << "' has the name of an mpteb key";
  }
  extra.insert(kTermsKey);
  Options().Read(map, this, extra);

  if (map.Has(kTermsKey)) {
    const YAML::Node list = map.node()[kTermsKey];
    if (!list.IsSequence()) {
      map.Fail(kTermsKey, "expected a list of term names (known: " +
                              term_registry->NamesList() + ")");
    }
    std::vector<std::string> listed;
    for (const YAML::Node& item : list) {
      const std::string name = item.IsScalar() ? item.as<std::string>() : "";
      if (!term_registry->Contains(name)) {
        const std::string nearest = NearestName(name, names);
        map.Fail(kTermsKey,
                 "unknown term '" + name + "'" +
                     (nearest.empty() ? std::string()
                                      : " (did you mean '" + nearest + "'?)") +
                     "; known terms: " + term_registry->NamesList());
      }
      if (std::find(listed.begin(), listed.end(), name) != listed.end()) {
        map.Fail(kTermsKey, "term '" + name + "' listed twice");
      }
      listed.push_back(name);
    }
    terms = listed;
  }
  for (const std::string& name : names) {
    if (!map.Has(name)) continue;
    if (std::find(terms.begin(), terms.end(), name) == terms.end()) {
      std::string list;
      for (const std::string& t : terms) list += (list.empty() ? "" : ", ") + t;
      map.Fail(name, "a section for a term that mpteb.terms does not list [" +
                         list +
                         "]: add it there, or remove the section (a listed "
                         "term is switched off with enabled: false)");
    }
    term_settings[name] = term_registry->Get(name).read(map.GetMap(name));
  }
}

std::vector<OptionDoc> MptebConfig::Describe(const std::string& prefix) const {
  std::vector<OptionDoc> docs;
  Options().Describe(*this, prefix, &docs);
  std::string listed;
  for (const std::string& t : terms) listed += (listed.empty() ? "" : ", ") + t;
  // The terms after base_planner and weight_optimaltime, as in the file.
  docs.insert(docs.begin() + 2,
              {prefix + kTermsKey, "[" + listed + "]", "",
               "list of: " + term_registry->NamesList(),
               "the social terms in every band, in this order"});
  // The listed terms' sections in their order, then the other terms'.
  std::vector<std::string> order = terms;
  for (const std::string& name : term_registry->Names()) {
    if (std::find(order.begin(), order.end(), name) == order.end()) {
      order.push_back(name);
    }
  }
  for (const std::string& name : order) {
    std::vector<OptionDoc> section =
        term_registry->Get(name).describe(prefix + name + ".");
    if (!section.empty() &&
        std::find(terms.begin(), terms.end(), name) == terms.end()) {
      section.front().help += "; not in " + prefix + kTermsKey;
    }
    docs.insert(docs.end(), section.begin(), section.end());
  }
  return docs;
}

std::vector<std::unique_ptr<SocialTerm>> MptebConfig::BuildTerms(
    const EdgeConfig* edges) const {
  CHECK(term_registry != nullptr);
  std::vector<std::unique_ptr<SocialTerm>> built;
  for (const std::string& name : terms) {
    const TermInfo& info = term_registry->Get(name);
    const auto it = term_settings.find(name);
    const TermSetting setting = it != term_settings.end()
                                    ? it->second
                                    : info.read(YamlMap(YAML::Node(), name));
    if (!setting.enabled) continue;
    if (edges != nullptr && !info.edge_type.empty() &&
        !edges->Enabled(info.edge_type)) {
      continue;
    }
    built.push_back(setting.build());
  }
  return built;
}

}  // namespace mpteb
