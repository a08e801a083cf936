// The Python module `mpteb` (python/README.md): a thin layer over the
// experiments, planners, predictors and terms.  mpteb::InputError becomes
// mpteb.InputError (a ValueError) with the same message.

#include <algorithm>
#include <string>
#include <vector>

#include "experiments/experiment.h"
#include "framework/input_error.h"
#include "framework/options.h"
#include "framework/version.h"
#include "planners/mpteb_config.h"
#include "planners/planner_factory.h"
#include "pybind11/pybind11.h"
#include "pybind11/stl.h"
#include "python/bindings.h"
#include "terms/builtin_terms.h"

namespace mpteb {
namespace python {
namespace {

namespace py = pybind11;

py::list DocList(const std::vector<OptionDoc>& docs) {
  py::list out;
  for (const OptionDoc& d : docs) {
    py::dict doc;
    doc["key"] = d.key;
    doc["default"] = d.default_value;
    doc["unit"] = d.unit;
    doc["range"] = d.range;
    doc["help"] = d.help;
    out.append(doc);
  }
  return out;
}

py::list Terms() {
  const TermRegistry& registry = BuiltinTermRegistry();
  const std::vector<std::string> listed = MptebConfig().terms;
  py::list out;
  for (const std::string& name : registry.Names()) {
    const TermInfo& info = registry.Get(name);
    py::dict term;
    term["name"] = info.name;
    term["help"] = info.help;
    term["edge_type"] = info.edge_type;
    term["default_on"] =
        std::find(listed.begin(), listed.end(), name) != listed.end();
    term["params"] = DocList(info.describe(""));
    out.append(term);
  }
  return out;
}

py::list ParamsList(const std::string& planner) {
  const std::vector<std::string> names = PlannerNames();
  if (!planner.empty() &&
      std::find(names.begin(), names.end(), planner) == names.end()) {
    std::string known;
    for (const std::string& n : names) known += (known.empty() ? "" : ", ") + n;
    throw InputError("planner '" + planner + "': expected one of " + known);
  }
  return DocList(DescribePlannerParams(planner));
}

}  // namespace

PYBIND11_MODULE(mpteb, m) {
  m.doc() =
      "mpteb: the MP-TEB local planner, its baselines, the 2-D simulator and "
      "the experiment runner (python/README.md).";
  py::register_exception<InputError>(m, "InputError", PyExc_ValueError);
  m.attr("__version__") = kVersion;
  m.attr("SCENARIO_DIR") = DefaultScenarioDirectory();
  m.def("planner_names", &PlannerNames,
        "The planners Planner() and "
        "run_episode() take.");
  m.def("terms", &Terms,
        "MP-TEB's cost terms: [{name, help, edge_type, default_on, params: "
        "[{key, default, unit, range, help}]}] (switch and weight them with "
        "terms={name: {enabled, weight, ...}}).");
  m.def("params_list", &ParamsList, py::arg("planner") = "",
        "Every key of a parameter file, as `mpteb params --list`: [{key, "
        "default, unit, range, help}].");
  BindPlanners(m);
  BindEpisodes(m);
}

}  // namespace python
}  // namespace mpteb
