#include "python/convert.h"

#include <cmath>
#include <filesystem>
#include <limits>

#include "framework/input_error.h"
#include "framework/yaml_include.h"
#include "planners/planner_factory.h"
#include "pybind11/numpy.h"
#include "terms/builtin_terms.h"

namespace mpteb {
namespace python {

YAML::Node ToYaml(py::handle value, const std::string& what) {
  if (value.is_none()) return YAML::Node(YAML::NodeType::Null);
  // bool before int: Python's bool is an int.
  if (py::isinstance<py::bool_>(value)) {
    return YAML::Node(value.cast<bool>() ? "true" : "false");
  }
  if (py::isinstance<py::int_>(value)) {
    return YAML::Node(py::str(value).cast<std::string>());
  }
  if (py::isinstance<py::float_>(value)) {
    const double x = value.cast<double>();
    if (std::isnan(x)) return YAML::Node(".nan");
    if (std::isinf(x)) return YAML::Node(x > 0 ? ".inf" : "-.inf");
    // 17 significant digits: the same double when read back.
    char buffer[40];
    std::snprintf(buffer, sizeof(buffer), "%.17g", x);
    return YAML::Node(std::string(buffer));
  }
  if (py::isinstance<py::str>(value)) {
    return YAML::Node(value.cast<std::string>());
  }
  if (py::isinstance<py::dict>(value)) {
    YAML::Node map(YAML::NodeType::Map);
    for (const auto& item : py::reinterpret_borrow<py::dict>(value)) {
      if (!py::isinstance<py::str>(item.first)) {
        throw InputError(what + ": key " +
                         py::repr(item.first).cast<std::string>() +
                         " is not a str");
      }
      const std::string key = item.first.cast<std::string>();
      map[key] = ToYaml(item.second, what + "." + key);
    }
    return map;
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    YAML::Node list(YAML::NodeType::Sequence);
    size_t i = 0;
    for (const py::handle item : value) {
      list.push_back(ToYaml(item, what + "[" + std::to_string(i++) + "]"));
    }
    return list;
  }
  // numpy scalars and other numbers.
  if (py::hasattr(value, "__float__") && !py::hasattr(value, "__len__")) {
    return ToYaml(py::float_(py::reinterpret_borrow<py::object>(value)), what);
  }
  throw InputError(what + ": " +
                   py::repr(py::type::handle_of(value)).cast<std::string>() +
                   " is no YAML value (dict, list, str, int, float, bool or "
                   "None)");
}

std::string PathString(py::handle value, const std::string& what) {
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::hasattr(value, "__fspath__")) {
    return value.attr("__fspath__")().cast<std::string>();
  }
  throw InputError(what + ": expected a path (str or os.PathLike), got " +
                   py::repr(py::type::handle_of(value)).cast<std::string>());
}

ParamsArgument ReadParams(py::handle params, py::handle terms) {
  ParamsArgument out;
  if (py::isinstance<py::dict>(params)) {
    out.node = ResolveYamlIncludes(ToYaml(params, "params"),
                                   std::filesystem::current_path().string(),
                                   out.source);
  } else if (!params.is_none()) {
    out.source = PathString(params, "params");
    out.node = LoadYamlFileWithIncludes(out.source);
  }
  if (!terms.is_none()) {
    if (!py::isinstance<py::dict>(terms)) {
      throw InputError(
          "terms: expected a dict of term name -> settings, e.g. "
          "{'predicted_human': {'weight': 50}}");
    }
    out.node = WithTermSettings(out.node, ToYaml(terms, "terms"), "terms",
                                BuiltinTermRegistry());
  }
  return out;
}

py::object StructuredArray(
    size_t rows,
    const std::vector<
        std::pair<std::string, std::pair<std::string, py::object>>>& columns) {
  py::module_ numpy = py::module_::import("numpy");
  py::list fields;
  for (const auto& [name, column] : columns) {
    fields.append(py::make_tuple(name, column.first));
  }
  py::object array = numpy.attr("zeros")(rows, numpy.attr("dtype")(fields));
  for (const auto& [name, column] : columns) {
    if (rows > 0) array[py::str(name)] = column.second;
  }
  return array;
}

namespace {

template <typename T>
py::object Column(const std::vector<T>& values) {
  py::list list;
  for (const T& v : values) list.append(v);
  return list;
}

// Doubles as a numpy array without a Python object per value.
py::object DoubleColumn(const std::vector<double>& values) {
  return py::array_t<double>(static_cast<py::ssize_t>(values.size()),
                             values.data());
}

py::object DoubleColumn(std::vector<double>&& values) {
  return DoubleColumn(static_cast<const std::vector<double>&>(values));
}

template <typename Map>
py::dict MapDict(const Map& map) {
  py::dict out;
  for (const auto& [key, value] : map) out[py::str(key)] = value;
  return out;
}

}  // namespace

py::object BandArray(const std::vector<TrajectoryPoint>& band) {
  std::vector<double> t, x, y, theta, v, omega;
  for (const TrajectoryPoint& q : band) {
    t.push_back(q.t);
    x.push_back(q.x);
    y.push_back(q.y);
    theta.push_back(q.theta);
    v.push_back(q.v);
    omega.push_back(q.omega);
  }
  return StructuredArray(band.size(), {{"t", {"f8", DoubleColumn(t)}},
                                       {"x", {"f8", DoubleColumn(x)}},
                                       {"y", {"f8", DoubleColumn(y)}},
                                       {"theta", {"f8", DoubleColumn(theta)}},
                                       {"v", {"f8", DoubleColumn(v)}},
                                       {"omega", {"f8", DoubleColumn(omega)}}});
}

py::dict PlanResultDict(const PlanResult& plan) {
  py::dict out;
  out["status"] = ToString(plan.status);
  out["reason"] = plan.reason;
  out["v"] = plan.v;
  out["omega"] = plan.omega;
  out["command"] = py::make_tuple(plan.v, plan.omega);
  out["band"] = BandArray(plan.trajectory);
  out["edges_per_type"] = MapDict(plan.edges_per_type);
  out["cost_per_edge_type"] = MapDict(plan.cost_per_edge_type);
  out["total_cost"] = plan.total_cost;
  out["solve_ms"] = plan.solve_ms;
  out["oscillating"] = plan.oscillating;
  return out;
}

py::dict EpisodeResultDict(const EpisodeResult& result) {
  py::dict out;
  out["planner"] = result.planner;
  out["scenario"] = result.scenario;
  out["seed"] = result.seed;
  py::dict limits;
  for (const RobotLimit& l : result.limits.limits) {
    py::dict limit;
    limit["value"] = l.value;
    limit["unit"] = l.unit;
    limit["from"] = l.from;
    limits[py::str(l.key)] = limit;
  }
  out["robot_limits"] = limits;
  out["robot_limit_disagreements"] = Column(result.limits.disagreements);
  for (const auto& [name, value] : result.metrics) out[py::str(name)] = value;

  const EpisodeTrajectory& tr = result.trajectory;
  if (!tr.t.empty()) {
    std::vector<std::pair<std::string, std::pair<std::string, py::object>>>
        columns = {{"t", {"f8", DoubleColumn(tr.t)}},
                   {"x", {"f8", DoubleColumn(tr.x)}},
                   {"y", {"f8", DoubleColumn(tr.y)}},
                   {"theta", {"f8", DoubleColumn(tr.theta)}},
                   {"v", {"f8", DoubleColumn(tr.v)}},
                   {"omega", {"f8", DoubleColumn(tr.omega)}}};
    const size_t people = tr.person_ids.size();
    for (size_t i = 0; i < people; ++i) {
      std::vector<double> px, py_;
      for (size_t s = 0; s < tr.t.size(); ++s) {
        px.push_back(tr.person_x[s * people + i]);
        py_.push_back(tr.person_y[s * people + i]);
      }
      const std::string id = std::to_string(tr.person_ids[i]);
      columns.push_back({"p" + id + "_x", {"f8", DoubleColumn(std::move(px))}});
      columns.push_back(
          {"p" + id + "_y", {"f8", DoubleColumn(std::move(py_))}});
    }
    out["trajectory"] = StructuredArray(tr.t.size(), columns);
  }

  const std::vector<CycleRecord>& cycles = result.cycles;
  std::vector<double> t, x, y, theta, v, omega, cmd_v, cmd_omega, planning,
      prediction;
  py::list status, people, reason, edges, costs;
  for (const CycleRecord& c : cycles) {
    t.push_back(c.t);
    x.push_back(c.pose.x);
    y.push_back(c.pose.y);
    theta.push_back(c.pose.theta);
    v.push_back(c.v);
    omega.push_back(c.omega);
    status.append(ToString(c.status));
    cmd_v.push_back(c.cmd_v);
    cmd_omega.push_back(c.cmd_omega);
    planning.push_back(c.planning_ms);
    prediction.push_back(c.prediction_ms);
    people.append(c.num_people);
    reason.append(c.reason);
    edges.append(MapDict(c.edges_per_type));
    costs.append(MapDict(c.cost_per_edge_type));
  }
  out["cycles"] = StructuredArray(
      cycles.size(), {{"t", {"f8", DoubleColumn(t)}},
                      {"x", {"f8", DoubleColumn(x)}},
                      {"y", {"f8", DoubleColumn(y)}},
                      {"theta", {"f8", DoubleColumn(theta)}},
                      {"v", {"f8", DoubleColumn(v)}},
                      {"omega", {"f8", DoubleColumn(omega)}},
                      {"status", {"U16", status}},
                      {"cmd_v", {"f8", DoubleColumn(cmd_v)}},
                      {"cmd_omega", {"f8", DoubleColumn(cmd_omega)}},
                      {"planning_ms", {"f8", DoubleColumn(planning)}},
                      {"prediction_ms", {"f8", DoubleColumn(prediction)}},
                      {"num_people", {"i4", people}},
                      {"reason", {"O", reason}},
                      {"edges_per_type", {"O", edges}},
                      {"cost_per_edge_type", {"O", costs}}});
  return out;
}

}  // namespace python
}  // namespace mpteb
