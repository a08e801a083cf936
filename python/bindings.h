#ifndef MPTEB_PYTHON_BINDINGS_H_
#define MPTEB_PYTHON_BINDINGS_H_

#include "pybind11/pybind11.h"

namespace mpteb {
namespace python {

// Each binding file adds its part of the module.
void BindEpisodes(pybind11::module_& m);  // episode_bindings.cc
void BindPlanners(pybind11::module_& m);  // planner_bindings.cc

}  // namespace python
}  // namespace mpteb

#endif  // MPTEB_PYTHON_BINDINGS_H_
