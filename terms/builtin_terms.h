#ifndef MPTEB_TERMS_BUILTIN_TERMS_H_
#define MPTEB_TERMS_BUILTIN_TERMS_H_

#include "terms/term_registry.h"

namespace mpteb {

// Registers the social terms of this library: human_like (eq. 5),
// predicted_human (eq. 6), priority_side (eq. 7), personal_space (beyond
// the paper).  Call once per registry; there is no static registration.
void RegisterBuiltinTerms(TermRegistry* registry);

// A registry with the built-in terms, made on first use.
const TermRegistry& BuiltinTermRegistry();

}  // namespace mpteb

#endif  // MPTEB_TERMS_BUILTIN_TERMS_H_
