#ifndef MPTEB_TERMS_TERM_REGISTRY_H_
#define MPTEB_TERMS_TERM_REGISTRY_H_

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "framework/options.h"
#include "framework/yaml_util.h"
#include "terms/social_term.h"

namespace mpteb {

// Makes a term for one planner (each planner has its own instances: a
// term's Prepare() keeps per-call state).
using TermBuilder = std::function<std::unique_ptr<SocialTerm>()>;

// One term's section of a config, as read.
struct TermSetting {
  // `enabled: false` in the section: the term stays out of the band.
  bool enabled = true;
  TermBuilder build;
};

// What the registry knows of one term.
struct TermInfo {
  // snake_case: the name in `mpteb: {terms: [...]}` and the key of the
  // term's own section (`mpteb: {<name>: {...}}`).
  std::string name;
  std::string help;  // one line, for `mpteb params --list`
  // The edge type the term adds: `edges: {<edge_type>: {enabled: false}}`
  // switches the term off as well.
  std::string edge_type;
  // Reads the term's section (an empty map gives the defaults); InputError
  // naming the file and the dotted key for anything wrong.
  std::function<TermSetting(const YamlMap& section)> read;
  // The section's keys with their defaults, each key after `prefix`.
  std::function<std::vector<OptionDoc>(const std::string& prefix)> describe;
};

// Name -> term.  Filled explicitly, as the edge registry: RegisterBuiltinTerms
// (terms/builtin_terms.h) and a program's own RegisterTerm calls; there are
// no static initialisers.
class TermRegistry {
 public:
  // CHECK-fails on an empty or duplicate name or a missing function.
  void Register(TermInfo info);

  bool Contains(const std::string& name) const;
  const TermInfo* Find(const std::string& name) const;
  // CHECK-fails for an unknown name.
  const TermInfo& Get(const std::string& name) const;
  std::vector<std::string> Names() const;  // sorted
  std::string NamesList() const;           // "a, b, c"
  // The edge types the terms add.
  std::vector<std::string> EdgeTypes() const;

 private:
  std::map<std::string, TermInfo> terms_;
};

// Registers term type Term, which has
//   static constexpr char kName[], kHelp[];  // registry name, one line
//   static constexpr const char* kEdgeType;  // the edge type it adds
//   struct Params { ... };                   // its section, with defaults
//   static const OptionTable<Params>& Options();
//   explicit Term(const Params& params);
// Its section also takes `enabled` (default true).
template <typename Term>
void RegisterTerm(TermRegistry* registry) {
  using Params = typename Term::Params;
  TermInfo info;
  info.name = Term::kName;
  info.help = Term::kHelp;
  info.edge_type = Term::kEdgeType;
  info.read = [](const YamlMap& section) {
    Params params;
    Term::Options().Read(section, &params, {"enabled"});
    TermSetting setting;
    setting.enabled = section.GetBool("enabled", true);
    setting.build = [params] { return std::make_unique<Term>(params); };
    return setting;
  };
  info.describe = [](const std::string& prefix) {
    std::vector<OptionDoc> docs = {
        {prefix + "enabled", "true", "", "true|false",
         std::string(Term::kHelp) + " (false: left out)"}};
    Term::Options().Describe(Params(), prefix, &docs);
    return docs;
  };
  registry->Register(std::move(info));
}

// A term of `registry` made from its section (an inline YAML map in a
// test, say); InputError as TermInfo::read.
std::unique_ptr<SocialTerm> MakeTerm(const TermRegistry& registry,
                                     const std::string& name,
                                     const YAML::Node& section,
                                     const std::string& source = "term");

}  // namespace mpteb

#endif  // MPTEB_TERMS_TERM_REGISTRY_H_
