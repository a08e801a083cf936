// mpteb.PlanRequest (with Obstacle and PredictedPerson), mpteb.Planner and
// mpteb.Predictor.

#include <array>
#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "framework/input_error.h"
#include "planners/band_checks.h"
#include "planners/planner_factory.h"
#include "planners/scene.h"
#include "predictors/predictor.h"
#include "predictors/predictor_factory.h"
#include "pybind11/eigen.h"
#include "pybind11/numpy.h"
#include "pybind11/pybind11.h"
#include "pybind11/stl.h"
#include "python/bindings.h"
#include "python/convert.h"

namespace mpteb {
namespace python {
namespace {

using Pose = std::array<double, 3>;

py::tuple PoseTuple(const Pose2d& p) {
  return py::make_tuple(p.x, p.y, p.theta);
}
Pose2d PoseOf(const Pose& p) { return {p[0], p[1], p[2]}; }

const char* TypeName(Obstacle::Type type) {
  switch (type) {
    case Obstacle::Type::kPoint:
      return "point";
    case Obstacle::Type::kCircle:
      return "circle";
    case Obstacle::Type::kSegment:
      return "segment";
    case Obstacle::Type::kPolygon:
      return "polygon";
  }
  return "point";
}

Obstacle::Type TypeOf(const std::string& name) {
  if (name == "point") return Obstacle::Type::kPoint;
  if (name == "circle") return Obstacle::Type::kCircle;
  if (name == "segment") return Obstacle::Type::kSegment;
  if (name == "polygon") return Obstacle::Type::kPolygon;
  throw InputError("Obstacle.type '" + name +
                   "': expected point, circle, segment or polygon");
}

// A planner with the parameters it was made from (which must outlive it).
class PyPlanner {
 public:
  PyPlanner(const std::string& name, py::handle params, py::handle terms,
            int threads) {
    if (threads < 1 || threads > 256) {
      throw InputError("threads " + std::to_string(threads) +
                       " out of range [1, 256]");
    }
    const ParamsArgument p = ReadParams(params, terms);
    params_ =
        std::make_unique<PlannerParams>(ReadPlannerParams(p.node, p.source));
    params_->threads = threads;
    planner_ = CreatePlanner(name, *params_);
  }

  py::dict Plan(const PlanRequest& request) {
    Check(request);
    PlanResult result;
    {
      py::gil_scoped_release release;
      result = planner_->Plan(request);
    }
    return PlanResultDict(result);
  }

  // The same call timed in C++, `count` times in a row: the baseline of
  // the bindings' overhead (python/bench/plan_overhead.py).  Milliseconds.
  std::vector<double> TimePlans(const PlanRequest& request, int count) {
    Check(request);
    if (count < 1) {
      throw InputError("count " + std::to_string(count) + " must be >= 1");
    }
    std::vector<double> ms;
    py::gil_scoped_release release;
    for (int i = 0; i < count; ++i) {
      const auto start = std::chrono::steady_clock::now();
      const PlanResult result = planner_->Plan(request);
      ms.push_back(std::chrono::duration<double, std::milli>(
                       std::chrono::steady_clock::now() - start)
                       .count());
      // Kept so that the call is not optimised away.
      if (result.trajectory.size() == static_cast<size_t>(-1)) break;
    }
    return ms;
  }

  void Reset() { planner_->Reset(); }
  std::string Name() const { return planner_->Name(); }

 private:
  static void Check(const PlanRequest& request) {
    const std::string invalid = ValidateRequest(request);
    if (!invalid.empty()) throw InputError("plan(): request: " + invalid);
  }

  std::unique_ptr<PlannerParams> params_;
  std::unique_ptr<LocalPlanner> planner_;
};

AgentHistory HistoryOf(py::handle item, const std::string& what) {
  if (!py::isinstance<py::dict>(item)) {
    throw InputError(what + ": expected a dict {id, positions, stamps}");
  }
  const py::dict d = py::reinterpret_borrow<py::dict>(item);
  for (const char* key : {"id", "positions", "stamps"}) {
    if (!d.contains(key)) {
      throw InputError(what + ": missing key '" + key + "'");
    }
  }
  AgentHistory h;
  try {
    h.id = d["id"].cast<int>();
    h.positions = d["positions"].cast<std::vector<Eigen::Vector2d>>();
    h.stamps = d["stamps"].cast<std::vector<double>>();
  } catch (const py::cast_error&) {
    throw InputError(what +
                     ": id an int, positions a sequence of (x, y), stamps a "
                     "sequence of numbers");
  }
  return h;
}

py::dict ForecastDict(const AgentForecast& f) {
  py::dict out;
  out["id"] = f.id;
  out["stamps"] = py::array_t<double>(static_cast<py::ssize_t>(f.stamps.size()),
                                      f.stamps.data());
  py::array_t<double> samples({static_cast<py::ssize_t>(f.samples.size()),
                               static_cast<py::ssize_t>(kPredLen),
                               static_cast<py::ssize_t>(2)});
  auto s = samples.mutable_unchecked<3>();
  for (size_t k = 0; k < f.samples.size(); ++k) {
    for (int j = 0; j < kPredLen; ++j) {
      s(k, j, 0) = f.samples[k](0, j);
      s(k, j, 1) = f.samples[k](1, j);
    }
  }
  out["samples"] = samples;
  return out;
}

class PyPredictor {
 public:
  explicit PyPredictor(const std::string& spec)
      : predictor_(CreatePredictor(spec)) {}

  py::dict Predict(py::handle people, int num_samples, uint64_t seed,
                   py::handle robot) const {
    if (num_samples < 1 || num_samples > 1000) {
      throw InputError("num_samples " + std::to_string(num_samples) +
                       " out of range [1, 1000]");
    }
    PredictorInput input;
    size_t i = 0;
    for (const py::handle item : people) {
      input.people.push_back(
          HistoryOf(item, "people[" + std::to_string(i++) + "]"));
    }
    if (!robot.is_none()) input.robot = HistoryOf(robot, "robot");
    PredictorOutput output;
    {
      py::gil_scoped_release release;
      output = predictor_->Predict(input, num_samples, seed);
    }
    py::dict out;
    py::list forecasts;
    for (const AgentForecast& f : output.people) {
      forecasts.append(ForecastDict(f));
    }
    out["people"] = forecasts;
    out["robot"] = output.robot ? py::object(ForecastDict(*output.robot))
                                : py::object(py::none());
    return out;
  }

  std::string Name() const { return predictor_->Name(); }

 private:
  std::unique_ptr<Predictor> predictor_;
};

}  // namespace

void BindPlanners(py::module_& m) {
  using py::arg;
  py::class_<Obstacle>(m, "Obstacle",
                       "A static or constant-velocity obstacle "
                       "(framework/obstacles.h).")
      .def_static("point", &Obstacle::Point, arg("x"), arg("y"))
      .def_static("circle", &Obstacle::Circle, arg("x"), arg("y"),
                  arg("radius"))
      .def_static("segment", &Obstacle::Segment, arg("ax"), arg("ay"),
                  arg("bx"), arg("by"))
      .def_static(
          "polygon",
          [](std::vector<Eigen::Vector2d> vertices) {
            if (vertices.size() < 3) {
              throw InputError(
                  "Obstacle.polygon: needs 3 or more vertices, "
                  "got " +
                  std::to_string(vertices.size()));
            }
            return Obstacle::Polygon(std::move(vertices));
          },
          arg("vertices"))
      .def_property(
          "type", [](const Obstacle& o) { return TypeName(o.type); },
          [](Obstacle& o, const std::string& t) { o.type = TypeOf(t); })
      .def_readwrite("points", &Obstacle::points)
      .def_readwrite("radius", &Obstacle::radius)
      .def_readwrite("velocity", &Obstacle::velocity)
      .def_readwrite("id", &Obstacle::id)
      .def("__repr__", [](const Obstacle& o) {
        return std::string("Obstacle.") + TypeName(o.type) + "(" +
               std::to_string(o.points.size()) + " points)";
      });

  py::class_<PredictedPerson>(m, "PredictedPerson",
                              "A person with predicted futures "
                              "(framework/predicted_person.h): samples[k][j] "
                              "at times[j] s from now, weights[k].")
      .def(py::init([](int id, const Eigen::Vector2d& position,
                       const Eigen::Vector2d& velocity, double radius,
                       std::vector<double> times,
                       std::vector<std::vector<Eigen::Vector2d>> samples,
                       py::handle weights) {
             PredictedPerson p;
             p.id = id;
             p.position = position;
             p.velocity = velocity;
             p.radius = radius;
             p.times = std::move(times);
             p.samples = std::move(samples);
             if (weights.is_none()) {
               p.weights.assign(p.samples.size(), p.samples.empty()
                                                      ? 0.0
                                                      : 1.0 / p.samples.size());
             } else {
               p.weights = weights.cast<std::vector<double>>();
             }
             return p;
           }),
           arg("id"), arg("position"),
           arg("velocity") = Eigen::Vector2d::Zero().eval(),
           arg("radius") = 0.3, arg("times") = std::vector<double>(),
           arg("samples") = std::vector<std::vector<Eigen::Vector2d>>(),
           arg("weights") = py::none())
      .def_readwrite("id", &PredictedPerson::id)
      .def_readwrite("position", &PredictedPerson::position)
      .def_readwrite("velocity", &PredictedPerson::velocity)
      .def_readwrite("radius", &PredictedPerson::radius)
      .def_readwrite("times", &PredictedPerson::times)
      .def_readwrite("samples", &PredictedPerson::samples)
      .def_readwrite("weights", &PredictedPerson::weights);

  py::class_<PlanRequest>(
      m, "PlanRequest",
      "One planning call's input (planners/planner.h): poses as (x, y, "
      "theta); list fields are copied in and out (assign a whole list).")
      .def(py::init([](const Pose& start, const Pose& goal,
                       const std::array<double, 2>& start_velocity,
                       const std::vector<Pose>& global_plan,
                       std::vector<Obstacle> obstacles,
                       std::vector<PredictedPerson> people,
                       std::vector<Eigen::Vector2d> via_points) {
             PlanRequest r;
             r.start = PoseOf(start);
             r.goal = PoseOf(goal);
             r.start_v = start_velocity[0];
             r.start_omega = start_velocity[1];
             for (const Pose& p : global_plan)
               r.global_plan.push_back(PoseOf(p));
             r.obstacles = std::move(obstacles);
             r.people = std::move(people);
             r.via_points = std::move(via_points);
             return r;
           }),
           arg("start"), arg("goal"),
           arg("start_velocity") = std::array<double, 2>{0.0, 0.0},
           arg("global_plan") = std::vector<Pose>(),
           arg("obstacles") = std::vector<Obstacle>(),
           arg("people") = std::vector<PredictedPerson>(),
           arg("via_points") = std::vector<Eigen::Vector2d>())
      .def_static(
          "standard_scene", [] { return StandardScene().request; },
          "The benchmarks' standard scene: (0, 0, 0) to (10, 0, 0) past five "
          "point obstacles.")
      .def_static(
          "from_scene_file",
          [](py::handle path) {
            return LoadScene(PathString(path, "path")).request;
          },
          arg("path"), "The request of a `mpteb plan` scene file.")
      .def_property(
          "start", [](const PlanRequest& r) { return PoseTuple(r.start); },
          [](PlanRequest& r, const Pose& p) { r.start = PoseOf(p); })
      .def_property(
          "goal", [](const PlanRequest& r) { return PoseTuple(r.goal); },
          [](PlanRequest& r, const Pose& p) { r.goal = PoseOf(p); })
      .def_property(
          "start_velocity",
          [](const PlanRequest& r) {
            return py::make_tuple(r.start_v, r.start_omega);
          },
          [](PlanRequest& r, const std::array<double, 2>& v) {
            r.start_v = v[0];
            r.start_omega = v[1];
          })
      .def_property(
          "global_plan",
          [](const PlanRequest& r) {
            py::list out;
            for (const Pose2d& p : r.global_plan) out.append(PoseTuple(p));
            return out;
          },
          [](PlanRequest& r, const std::vector<Pose>& plan) {
            r.global_plan.clear();
            for (const Pose& p : plan) r.global_plan.push_back(PoseOf(p));
          })
      .def_readwrite("obstacles", &PlanRequest::obstacles)
      .def_readwrite("people", &PlanRequest::people)
      .def_readwrite("via_points", &PlanRequest::via_points)
      .def_readwrite("robot_prediction", &PlanRequest::robot_prediction);

  py::class_<PyPlanner>(
      m, "Planner",
      R"(A local planner: Planner(name, params=None, terms=None, threads=2).

name: one of planner_names(); params and terms as run_episode's.
plan(request) returns {status, reason, v, omega, command, band (structured
array t, x, y, theta, v, omega), edges_per_type, cost_per_edge_type,
total_cost, solve_ms, oscillating}; the planner warm-starts from its
previous call until reset().  The GIL is released while it plans.)")
      .def(py::init<const std::string&, py::handle, py::handle, int>(),
           arg("name"), arg("params") = py::none(), arg("terms") = py::none(),
           arg("threads") = 2)
      .def("plan", &PyPlanner::Plan, arg("request"))
      .def("time_plans", &PyPlanner::TimePlans, arg("request"), arg("count"),
           "Plans `request` `count` times in C++ and returns each call's wall "
           "time in ms (the benchmark's baseline).")
      .def("reset", &PyPlanner::Reset)
      .def_property_readonly("name", &PyPlanner::Name);

  py::class_<PyPredictor>(
      m, "Predictor",
      R"(A people predictor: Predictor(spec), spec cv, linear or a Social GAN model file.

predict(people, num_samples=3, seed=0, robot=None): people a list of
{id, positions (n x 2, oldest first, 0.4 s apart), stamps (n)}; returns
{people: [{id, stamps (12), samples (K x 12 x 2)}], robot}.)")
      .def(py::init<const std::string&>(), arg("spec"))
      .def("predict", &PyPredictor::Predict, arg("people"),
           arg("num_samples") = 3, arg("seed") = 0, arg("robot") = py::none())
      .def_property_readonly("name", &PyPredictor::Name);
}

}  // namespace python
}  // namespace mpteb
