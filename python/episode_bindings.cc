// mpteb.run_episode, mpteb.run_experiment and mpteb.Simulator.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "experiments/episode.h"
#include "experiments/experiment.h"
#include "framework/input_error.h"
#include "glog/logging.h"
#include "pybind11/pybind11.h"
#include "pybind11/stl.h"
#include "python/bindings.h"
#include "python/convert.h"
#include "sim/simulator.h"

namespace mpteb {
namespace python {
namespace {

constexpr long long kMaxSeed = 2147483647;

// The arguments every episode entry point shares, as EpisodeOptions.
EpisodeOptions EpisodeOptionsOf(py::handle scenario, const std::string& planner,
                                py::handle seed, py::handle params,
                                const std::string& predictor,
                                const std::string& perception, int num_samples,
                                py::handle terms, int threads,
                                py::handle scenario_overrides) {
  EpisodeOptions options;
  options.scenario_file = PathString(scenario, "scenario");
  options.planner = planner;
  if (!seed.is_none()) {
    if (!py::isinstance<py::int_>(seed) || py::isinstance<py::bool_>(seed)) {
      throw InputError("seed: expected an int in [0, 2147483647], got " +
                       py::repr(seed).cast<std::string>());
    }
    // As the tool's --seed; RunEpisode says the same for too large ones.
    const py::object value = py::reinterpret_borrow<py::object>(seed);
    if (!value.attr("__ge__")(0).cast<bool>() ||
        !value.attr("__le__")(kMaxSeed).cast<bool>()) {
      throw InputError("seed " + py::repr(value).cast<std::string>() +
                       " out of range [0, 2147483647]");
    }
    options.seed = value.cast<uint64_t>();
  }
  const ParamsArgument p = ReadParams(params, terms);
  options.params = p.node;
  options.params_source = p.source;
  options.predictor = predictor;
  options.perception = perception;
  options.num_samples = num_samples;
  options.planner_threads = threads;
  options.scenario_overrides = ToYaml(scenario_overrides, "scenario_overrides");
  return options;
}

py::dict RunEpisodePy(py::handle scenario, const std::string& planner,
                      py::handle seed, py::handle params,
                      const std::string& predictor,
                      const std::string& perception, int num_samples,
                      py::handle terms, int threads,
                      py::handle scenario_overrides, py::handle out_dir,
                      bool render) {
  EpisodeOptions options =
      EpisodeOptionsOf(scenario, planner, seed, params, predictor, perception,
                       num_samples, terms, threads, scenario_overrides);
  if (!out_dir.is_none()) options.out_dir = PathString(out_dir, "out_dir");
  options.render = render;
  options.keep_trajectory = true;
  EpisodeResult result;
  {
    py::gil_scoped_release release;
    result = RunEpisode(options);
  }
  return EpisodeResultDict(result);
}

py::list RunExperimentPy(py::handle grid, int jobs, int threads) {
  if (jobs < 1 || jobs > 256) {
    throw InputError("jobs " + std::to_string(jobs) + " out of range [1, 256]");
  }
  if (threads < 1 || threads > 256) {
    throw InputError("threads " + std::to_string(threads) +
                     " out of range [1, 256]");
  }
  ExperimentSpec spec;
  if (py::isinstance<py::dict>(grid)) {
    // Scenario paths relative to the working directory, as a file's are to
    // its folder.
    spec = ParseExperiment(ToYaml(grid, "experiment"), "experiment",
                           std::filesystem::current_path().string());
  } else {
    spec = LoadExperiment(PathString(grid, "grid"));
  }
  const std::vector<RunSpec> runs = ExpandGrid(spec);
  RunTable table;
  {
    py::gil_scoped_release release;
    ValidateGrid(spec, runs, threads);
    ExperimentRunOptions options;
    options.jobs = jobs;
    options.planner_threads = threads;
    table = RunExperiment(runs, spec.num_samples, options);
  }
  // runs.csv's column names; the values in FormatExactRow's order.
  std::vector<std::string> columns;
  const std::string header = RunsCsvHeader(table.metric_names);
  for (size_t start = 0;;) {
    const size_t comma = header.find(',', start);
    columns.push_back(header.substr(start, comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  constexpr size_t kKeys = 8;
  CHECK_EQ(columns.size(), kKeys + table.metric_names.size());
  py::list rows;
  for (const RunRow& r : table.rows) {
    const py::object keys[kKeys] = {
        py::int_(r.index),  py::str(r.scenario),   py::str(r.planner),
        py::str(r.variant), py::str(r.predictor),  py::str(r.perception),
        py::int_(r.seed),   py::str(r.config_hash)};
    py::dict row;
    for (size_t i = 0; i < kKeys; ++i) row[py::str(columns[i])] = keys[i];
    for (size_t i = 0; i < r.metrics.size(); ++i) {
      row[py::str(columns[kKeys + i])] = r.metrics[i];
    }
    rows.append(row);
  }
  return rows;
}

// The gym-like stepping simulator: an EpisodeStepper remade by reset().
class PySimulator {
 public:
  explicit PySimulator(EpisodeOptions options) : options_(std::move(options)) {
    options_.keep_trajectory = true;
    Reset();
  }

  py::dict Reset() {
    stepper_.reset();
    stepper_ = std::make_unique<EpisodeStepper>(options_);
    return Observation();
  }

  py::dict Step(double v, double omega) {
    if (!std::isfinite(v) || !std::isfinite(omega)) {
      throw InputError("step(v, omega): the command must be finite, got (" +
                       py::repr(py::float_(v)).cast<std::string>() + ", " +
                       py::repr(py::float_(omega)).cast<std::string>() + ")");
    }
    CheckRunning("step");
    PlanResult command;
    command.status = PlanStatus::kOk;
    command.v = v;
    command.omega = omega;
    {
      py::gil_scoped_release release;
      stepper_->Step(command);
    }
    return Observation();
  }

  PlanRequest Request() {
    CheckRunning("request");
    py::gil_scoped_release release;
    return stepper_->Request();
  }

  py::dict PlanStep() {
    CheckRunning("plan_step");
    PlanResult plan;
    {
      py::gil_scoped_release release;
      plan = stepper_->Cycle();
    }
    return PlanResultDict(plan);
  }

  bool Done() const { return stepper_->Done(); }
  double Time() const { return stepper_->Simulator().time(); }

  std::string End() const {
    switch (stepper_->Simulator().end()) {
      case sim::Simulator::End::kRunning:
        return "running";
      case sim::Simulator::End::kGoal:
        return "goal";
      case sim::Simulator::End::kTimeout:
        return "timeout";
      case sim::Simulator::End::kCollision:
        return "collision";
    }
    return "running";
  }

  py::dict Robot() const {
    const sim::RobotState& r = stepper_->Simulator().robot();
    py::dict out;
    out["x"] = r.x;
    out["y"] = r.y;
    out["theta"] = r.theta;
    out["v"] = r.v;
    out["omega"] = r.omega;
    out["radius"] = stepper_->Simulator().scenario().robot.radius;
    return out;
  }

  py::list People() const {
    py::list out;
    for (const sim::Person& p : stepper_->Simulator().people()) {
      if (!p.active) continue;
      py::dict person;
      person["id"] = p.id;
      person["x"] = p.position.x();
      person["y"] = p.position.y();
      person["vx"] = p.velocity.x();
      person["vy"] = p.velocity.y();
      person["radius"] = p.radius;
      out.append(person);
    }
    return out;
  }

  py::list Tracks() const {
    py::list out;
    for (const sim::Track& t : stepper_->Simulator().tracks()) {
      py::dict track;
      track["id"] = t.id;
      track["x"] = t.position.x();
      track["y"] = t.position.y();
      track["vx"] = t.velocity.x();
      track["vy"] = t.velocity.y();
      out.append(track);
    }
    return out;
  }

  std::vector<Obstacle> WorldObstacles() const {
    return stepper_->Simulator().world().obstacles();
  }

  py::dict Result() {
    EpisodeResult result;
    {
      py::gil_scoped_release release;
      result = stepper_->Result();
    }
    return EpisodeResultDict(result);
  }

  py::dict Observation() const {
    py::dict out;
    out["time"] = Time();
    out["robot"] = Robot();
    out["people"] = People();
    out["done"] = Done();
    out["end"] = End();
    return out;
  }

 private:
  void CheckRunning(const char* what) const {
    if (stepper_->Done()) {
      char time[32];
      std::snprintf(time, sizeof(time), "%.2f", Time());
      throw InputError(std::string(what) + "(): the episode is over (" + End() +
                       " at t = " + time + " s); call reset()");
    }
  }

  EpisodeOptions options_;
  std::unique_ptr<EpisodeStepper> stepper_;
};

}  // namespace

void BindEpisodes(py::module_& m) {
  using py::arg;
  m.def("run_episode", &RunEpisodePy, arg("scenario"), arg("planner") = "teb",
        arg("seed") = py::none(), arg("params") = py::none(),
        arg("predictor") = "cv", arg("perception") = "gt",
        arg("num_samples") = 3, arg("terms") = py::none(), arg("threads") = 2,
        arg("scenario_overrides") = py::none(), arg("out_dir") = py::none(),
        arg("render") = false,
        R"(Runs one closed-loop episode, as `mpteb run` does.

scenario: a scenario YAML file (str or os.PathLike); planner: one of
planner_names(); seed: int in [0, 2147483647] replacing the file's
simulation.seed (None: the file's); params: None, a dict (a parameter
file's root, merged like a file, `include:` relative to the working
directory) or a parameter file; predictor: cv, linear, sgan, oracle or a
Social GAN model file; perception: gt or sim; terms: MP-TEB's terms
switched and weighted, e.g. {'predicted_human': {'weight': 50},
'personal_space': {'enabled': True}}; scenario_overrides: a dict merged
into the scenario file; out_dir: also write the tool's files there.
Returns a dict: the keys of metrics.json, plus `trajectory` and `cycles`
(numpy structured arrays with the columns of trajectory.csv and
cycles.csv).  The GIL is released while the episode runs.  InputError on
bad input, with the tool's messages.)");
  m.def("run_experiment", &RunExperimentPy, arg("grid"), arg("jobs") = 2,
        arg("threads") = 2,
        R"(Runs an experiment grid, as `mpteb experiment` does.

grid: an experiment file (str or os.PathLike) or a dict of its keys
(scenarios by name or relative to the working directory).  jobs: episodes
in parallel, threads: each hteb/mpteb planner's.  Returns one dict per
episode with the columns of runs.csv (for pandas.DataFrame), in grid
order.  The GIL is released while it runs.)");

  py::class_<PySimulator>(m, "Simulator",
                          R"(A gym-like episode, stepped from Python.

Simulator(scenario, seed=None, planner='teb', params=None, predictor='cv',
perception='gt', num_samples=3, terms=None, threads=2,
scenario_overrides=None) loads the scenario as run_episode does.
step(v, omega) applies a command for one control period (the robot clamps
it to its limits); request() is the PlanRequest the episode's planner would
get now (tracks, predictions, route, obstacles in sensor range);
plan_step() is one of run_episode's cycles with the episode's planner (a
loop of plan_step() gives run_episode's metrics).  Cycles stepped with
step() count as planner status 'ok'.)")
      .def(py::init([](py::handle scenario, py::handle seed,
                       const std::string& planner, py::handle params,
                       const std::string& predictor,
                       const std::string& perception, int num_samples,
                       py::handle terms, int threads,
                       py::handle scenario_overrides) {
             return std::make_unique<PySimulator>(EpisodeOptionsOf(
                 scenario, planner, seed, params, predictor, perception,
                 num_samples, terms, threads, scenario_overrides));
           }),
           arg("scenario"), arg("seed") = py::none(), arg("planner") = "teb",
           arg("params") = py::none(), arg("predictor") = "cv",
           arg("perception") = "gt", arg("num_samples") = 3,
           arg("terms") = py::none(), arg("threads") = 2,
           arg("scenario_overrides") = py::none())
      .def("reset", &PySimulator::Reset,
           "Starts the episode again (same seed); returns the observation.")
      .def("step", &PySimulator::Step, arg("v"), arg("omega"),
           "Drives (v m/s, omega rad/s) for one control period; returns the "
           "observation {time, robot, people, done, end}.")
      .def("request", &PySimulator::Request,
           "The PlanRequest of this cycle (what the episode's planner gets).")
      .def("plan_step", &PySimulator::PlanStep,
           "One cycle with the episode's planner; returns its plan (as "
           "Planner.plan).")
      .def("done", &PySimulator::Done)
      .def("time", &PySimulator::Time, "Simulation time, s.")
      .def("end", &PySimulator::End, "running, goal, timeout or collision.")
      .def("robot", &PySimulator::Robot,
           "{x, y, theta, v, omega, radius} of the robot.")
      .def("people", &PySimulator::People,
           "The people present: [{id, x, y, vx, vy, radius}] (true state).")
      .def("tracks", &PySimulator::Tracks,
           "The perception's tracks: [{id, x, y, vx, vy}].")
      .def("obstacles", &PySimulator::WorldObstacles,
           "The world's static obstacles (walls as segments, ...).")
      .def("observation", &PySimulator::Observation)
      .def("result", &PySimulator::Result,
           "The metrics up to now, with trajectory and cycles (as "
           "run_episode's).");
}

}  // namespace python
}  // namespace mpteb
