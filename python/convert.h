#ifndef MPTEB_PYTHON_CONVERT_H_
#define MPTEB_PYTHON_CONVERT_H_

// Conversions between Python values and the project's types, shared by
// the binding files.

#include <string>
#include <utility>
#include <vector>

#include "experiments/episode.h"
#include "planners/planner.h"
#include "pybind11/pybind11.h"
#include "yaml-cpp/yaml.h"

namespace mpteb {
namespace python {

namespace py = pybind11;

// A Python value (dict with str keys, list, tuple, str, int, float, bool,
// None) as YAML; InputError naming `what` and the offending key for
// anything else.
YAML::Node ToYaml(py::handle value, const std::string& what);

// A `params=` argument as the tool's --params: None (the defaults), a dict
// (a parameter file's root, `include:` relative to the working directory)
// or a path of a parameter file; with `terms=` (WithTermSettings) on top.
struct ParamsArgument {
  YAML::Node node;
  std::string source = "params";  // for messages, as the tool's file name
};
ParamsArgument ReadParams(py::handle params, py::handle terms);

// A path argument (str or os.PathLike) as a string; InputError naming
// `what` for anything else.
std::string PathString(py::handle value, const std::string& what);

// A numpy structured array of `rows` rows from columns (name, numpy dtype
// string, values as a sequence of `rows` entries).
py::object StructuredArray(
    size_t rows,
    const std::vector<
        std::pair<std::string, std::pair<std::string, py::object>>>& columns);

// A planned band as a structured array (t, x, y, theta, v, omega).
py::object BandArray(const std::vector<TrajectoryPoint>& band);
// PlanResult as a dict: status, reason, v, omega, command, band,
// edges_per_type, cost_per_edge_type, total_cost, solve_ms, oscillating.
py::dict PlanResultDict(const PlanResult& plan);
// EpisodeResult as a dict: the keys of metrics.json (planner, scenario,
// seed, robot_limits, robot_limit_disagreements, every metric; NaN where
// metrics.json has null), plus `trajectory` (trajectory.csv's columns; only
// when the result kept it) and `cycles` (cycles.csv's columns and each
// cycle's edges_per_type and cost_per_edge_type).
py::dict EpisodeResultDict(const EpisodeResult& result);

}  // namespace python
}  // namespace mpteb

#endif  // MPTEB_PYTHON_CONVERT_H_
