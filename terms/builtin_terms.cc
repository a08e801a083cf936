#include "terms/builtin_terms.h"

#include "glog/logging.h"
#include "terms/term_human_like.h"
#include "terms/term_personal_space.h"
#include "terms/term_predicted_human.h"
#include "terms/term_priority_side.h"

namespace mpteb {

void RegisterBuiltinTerms(TermRegistry* registry) {
  CHECK(registry != nullptr);
  RegisterTerm<HumanLikeTerm>(registry);
  RegisterTerm<PredictedHumanTerm>(registry);
  RegisterTerm<PrioritySideTerm>(registry);
  RegisterTerm<PersonalSpaceTerm>(registry);
}

const TermRegistry& BuiltinTermRegistry() {
  static const TermRegistry* const registry = [] {
    auto* r = new TermRegistry();
    RegisterBuiltinTerms(r);
    return r;
  }();
  return *registry;
}

}  // namespace mpteb
