# The Python module against the tool: same metrics bit for bit, the same
# error messages, the GIL released while episodes run.
import json
import math
import subprocess
import threading

import numpy as np
import pytest

import mpteb


def tool_run(tool, args, tmp_path, name="out"):
    out = tmp_path / name
    proc = subprocess.run([str(tool), "run", *map(str, args), "--out", str(out)],
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    with open(out / "metrics.json") as f:
        return json.load(f), out


def tool_error(tool, args):
    proc = subprocess.run([str(tool), *map(str, args)], capture_output=True,
                          text=True)
    assert proc.returncode == 1, proc.stdout + proc.stderr
    line = proc.stderr.strip().splitlines()[-1]
    prefix = "mpteb: error: "
    assert line.startswith(prefix), line
    return line[len(prefix):]


def same_value(a, b):
    # metrics.json writes NaN as null.
    if b is None:
        b = math.nan
    if isinstance(a, float) and isinstance(b, float) and math.isnan(a):
        return math.isnan(b)
    return a == b


def json_number(x):
    # metrics.json writes "%.10g" (experiments/episode.cc JsonNumber); the
    # full 17 digits are compared with runs_exact.csv below.
    return float(f"{x:.10g}") if isinstance(x, float) and math.isfinite(x) else x


def assert_same_metrics(result, metrics_json):
    compared = 0
    for key, value in metrics_json.items():
        if key.endswith("_ms"):  # wall time (experiments IsTimingMetric)
            continue
        assert key in result, key
        if key == "cycles":  # the dict's cycles are the records
            assert len(result["cycles"]) == value
        elif key in ("robot_limits", "robot_limit_disagreements"):
            assert result[key] == value, key
        else:
            assert same_value(json_number(result[key]), value), (
                key, result[key], value)
        compared += 1
    assert compared > 30


@pytest.mark.parametrize("planner", ["dwa", "teb", "mpteb"])
def test_run_episode_matches_the_tool(tool, oncoming, tmp_path, planner):
    expected, out = tool_run(
        tool, ["--scenario", oncoming, "--planner", planner, "--seed", 3], tmp_path)
    result = mpteb.run_episode(scenario=oncoming, planner=planner, seed=3)
    assert_same_metrics(result, expected)
    # Every metrics.json key is in the dict, in the same order.
    assert [k for k in result if k in expected] == list(expected)

    # trajectory: trajectory.csv's columns (the file has 9 digits).
    header = (out / "trajectory.csv").read_text().splitlines()[0].split(",")
    trajectory = result["trajectory"]
    assert list(trajectory.dtype.names) == header
    csv = np.genfromtxt(out / "trajectory.csv", delimiter=",", skip_header=1)
    assert csv.shape[0] == len(trajectory)
    for i, name in enumerate(header):
        np.testing.assert_allclose(trajectory[name], csv[:, i], rtol=1e-8,
                                   atol=1e-8, equal_nan=True)
    # cycles: one row per cycle, the commands of cycles.csv.
    cycles = result["cycles"]
    assert len(cycles) == expected["cycles"]
    assert set(cycles["status"]) <= {"ok", "goal_reached", "infeasible", "failed"}
    rows = (out / "cycles.csv").read_text().splitlines()[1:]
    assert len(rows) == len(cycles)
    np.testing.assert_allclose(
        cycles["cmd_v"], [float(r.split(",")[7]) for r in rows], rtol=1e-8, atol=1e-8)


def test_params_dict_equals_params_file(tool, oncoming, tmp_path):
    params_file = tmp_path / "params.yaml"
    params_file.write_text(
        "max_vel_x: 0.7\nweight_obstacle: 60.5\n"
        "mpteb:\n  predicted_human: {weight: 37.25}\n  give_way: {enabled: false}\n")
    expected, _ = tool_run(
        tool, ["--scenario", oncoming, "--planner", "mpteb", "--seed", 2,
               "--params", params_file], tmp_path)
    params = {"max_vel_x": 0.7, "weight_obstacle": 60.5,
              "mpteb": {"predicted_human": {"weight": 37.25},
                        "give_way": {"enabled": False}}}
    from_dict = mpteb.run_episode(scenario=oncoming, planner="mpteb", seed=2,
                                  params=params)
    from_file = mpteb.run_episode(scenario=str(oncoming), planner="mpteb", seed=2,
                                  params=params_file)
    assert_same_metrics(from_file, expected)
    # The dict names its source "params", the file its path.
    limits = {k: v["value"] for k, v in from_dict["robot_limits"].items()}
    assert limits["max_vel_x"] == 0.7
    for key, value in expected.items():
        if not key.endswith("_ms") and key not in (
                "robot_limits", "robot_limit_disagreements", "cycles"):
            assert same_value(json_number(from_dict[key]), value), key
    # terms= is the same as the mpteb section.
    via_terms = mpteb.run_episode(
        scenario=oncoming, planner="mpteb", seed=2,
        params={"max_vel_x": 0.7, "weight_obstacle": 60.5,
                "mpteb": {"give_way": {"enabled": False}}},
        terms={"predicted_human": {"weight": 37.25}})
    for key, value in expected.items():
        if not key.endswith("_ms") and key not in (
                "robot_limits", "robot_limit_disagreements", "cycles"):
            assert same_value(json_number(via_terms[key]), value), key


def test_input_errors_carry_the_tools_messages(tool, oncoming, tmp_path):
    missing = tmp_path / "no_such.yaml"
    message = tool_error(tool, ["run", "--scenario", missing, "--planner", "teb",
                                "--out", tmp_path / "o1"])
    with pytest.raises(mpteb.InputError) as error:
        mpteb.run_episode(scenario=missing, planner="teb")
    assert str(error.value) == message
    assert isinstance(error.value, ValueError)

    bad_params = tmp_path / "bad.yaml"
    bad_params.write_text("mpteb: {predicted_human: {weight: -1}}\n")
    message = tool_error(tool, ["run", "--scenario", oncoming, "--planner", "mpteb",
                                "--params", bad_params, "--out", tmp_path / "o2"])
    with pytest.raises(mpteb.InputError) as error:
        mpteb.run_episode(scenario=oncoming, planner="mpteb", params=bad_params)
    assert str(error.value) == message
    assert "predicted_human.weight" in message

    message = tool_error(tool, ["run", "--scenario", oncoming, "--planner", "teb",
                                "--predictor", "nonsense", "--out", tmp_path / "o3"])
    with pytest.raises(mpteb.InputError) as error:
        mpteb.run_episode(scenario=oncoming, planner="teb", predictor="nonsense")
    assert str(error.value) == message

    with pytest.raises(mpteb.InputError, match="unknown key"):
        mpteb.run_episode(scenario=oncoming, planner="teb",
                          params={"max_vel_xx": 1.0})
    with pytest.raises(mpteb.InputError, match=r"seed -1 out of range \[0, 2147483647\]"):
        mpteb.run_episode(scenario=oncoming, seed=-1)
    with pytest.raises(mpteb.InputError, match="seed 2147483648 out of range"):
        mpteb.run_episode(scenario=oncoming, seed=2147483648)
    with pytest.raises(mpteb.InputError, match="perception 'x': expected gt or sim"):
        mpteb.run_episode(scenario=oncoming, perception="x")
    with pytest.raises(mpteb.InputError, match="unknown term"):
        mpteb.run_episode(scenario=oncoming, planner="mpteb",
                          terms={"no_such_term": {"weight": 1}})
    with pytest.raises(mpteb.InputError, match="params.mpteb: .* is no YAML value"):
        mpteb.run_episode(scenario=oncoming, params={"mpteb": object()})
    with pytest.raises(mpteb.InputError, match="jobs 0 out of range"):
        mpteb.run_experiment({"scenarios": [str(oncoming)], "planners": ["dwa"],
                              "seeds": [1]}, jobs=0)
    with pytest.raises(mpteb.InputError):
        mpteb.Planner("no_such_planner")


def test_simulator_plan_step_is_run_episode(oncoming):
    expected = mpteb.run_episode(scenario=oncoming, planner="teb", seed=4)
    sim = mpteb.Simulator(oncoming, seed=4, planner="teb")
    steps = 0
    while not sim.done():
        plan = sim.plan_step()
        assert plan["status"] in ("ok", "goal_reached", "infeasible", "failed")
        steps += 1
    result = sim.result()
    assert steps == len(expected["cycles"])
    for key, value in expected.items():
        if key.endswith("_ms") or key in ("trajectory", "cycles"):
            continue
        assert same_value(result[key], value), key
    np.testing.assert_array_equal(result["trajectory"]["x"],
                                  expected["trajectory"]["x"])
    # reset() starts the same episode again.
    sim.reset()
    assert sim.time() == 0.0 and not sim.done()
    sim.plan_step()
    assert sim.result()["cycles"][0]["cmd_v"] == expected["cycles"][0]["cmd_v"]


def test_simulator_with_a_python_policy(oncoming):
    sim = mpteb.Simulator(oncoming, seed=1)
    obs = sim.reset()
    assert obs["time"] == 0.0 and not obs["done"]
    assert [p["id"] for p in sim.people()] == [1]
    start = sim.robot()
    # Drive straight ahead at 0.5 m/s: the robot moves along +x.
    for _ in range(20):
        obs = sim.step(0.5, 0.0)
    assert obs["robot"]["x"] > start["x"] + 0.5
    assert abs(obs["robot"]["y"]) < 1e-6
    assert obs["time"] > 0.0
    # The request the episode's planner would get, planned by a Planner.
    request = sim.request()
    assert request.goal[0] == 5.0
    assert len(request.people) == 1 and len(request.people[0].samples) == 3
    plan = mpteb.Planner("teb").plan(request)
    obs = sim.step(*plan["command"])
    with pytest.raises(mpteb.InputError, match="must be finite"):
        sim.step(float("nan"), 0.0)
    while not sim.done():
        sim.step(0.0, 0.0)
    assert sim.end() == "timeout"
    with pytest.raises(mpteb.InputError, match="the episode is over"):
        sim.step(0.1, 0.0)
    result = sim.result()
    assert result["timeout"] == 1.0 and result["reached_goal"] == 0.0


def test_gil_released_while_episodes_run():
    # crowd_10 with MP-TEB: seconds per episode.
    scenario = mpteb.SCENARIO_DIR + "/crowd_10.yaml"
    sequential = [mpteb.run_episode(scenario=scenario, planner="mpteb", seed=s)
                  for s in (1, 2)]
    results = {}
    finished = []

    def run(seed):
        results[seed] = mpteb.run_episode(scenario=scenario, planner="mpteb",
                                          seed=seed)
        finished.append(seed)

    threads = [threading.Thread(target=run, args=(s,)) for s in (1, 2)]
    for t in threads:
        t.start()
    # While the episodes run, this thread counts (a few milliseconds of
    # Python): with the GIL held by an episode it could not count until that
    # episode returned.
    counted = 0
    while counted < 20000:
        counted += 1
    assert finished == [], "an episode finished before the count: GIL held?"
    for t in threads:
        t.join()
    assert sorted(finished) == [1, 2]
    # Two episodes at once give what each gives alone.
    for seed, expected in zip((1, 2), sequential):
        for key, value in expected.items():
            if key.endswith("_ms") or key in ("trajectory", "cycles"):
                continue
            assert same_value(results[seed][key], value), key


def test_run_experiment_matches_the_tool(tool, oncoming, tmp_path):
    grid = {"name": "py", "scenarios": [str(oncoming)], "planners": ["dwa", "teb"],
            "seeds": [1, 2],
            "variants": [{"name": "default"},
                         {"name": "slow", "params": {"max_vel_x": 0.5}}]}
    experiment = tmp_path / "py.yaml"
    experiment.write_text(json.dumps(grid))  # JSON is YAML
    proc = subprocess.run([str(tool), "experiment", str(experiment), "--out",
                           str(tmp_path / "exp"), "--jobs", "2"],
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    lines = (tmp_path / "exp" / "runs_exact.csv").read_text().splitlines()
    header = lines[0].split(",")
    rows = mpteb.run_experiment(grid, jobs=2)
    from_file = mpteb.run_experiment(experiment, jobs=1)
    assert len(rows) == len(lines) - 1 == 8
    assert list(rows[0].keys()) == header
    exact = sorted((line.split(",") for line in lines[1:]), key=lambda r: int(r[0]))
    for row, other, csv in zip(rows, from_file, exact):
        for name, text in zip(header, csv):
            if name.endswith("_ms"):
                continue
            if isinstance(row[name], float):
                expected = float(text) if text not in ("", "nan") else math.nan
                assert same_value(row[name], None if math.isnan(expected)
                                  else expected), name
                assert same_value(other[name], None if math.isnan(expected)
                                  else expected), name
            else:
                assert str(row[name]) == text, name


def test_terms_listed_switched_and_weighted():
    terms = {t["name"]: t for t in mpteb.terms()}
    assert {"human_like", "predicted_human", "priority_side",
            "personal_space"} <= set(terms)
    assert terms["predicted_human"]["default_on"]
    assert not terms["personal_space"]["default_on"]
    keys = [p["key"] for p in terms["predicted_human"]["params"]]
    assert "enabled" in keys and "weight" in keys

    request = mpteb.PlanRequest.standard_scene()
    request.people = [
        mpteb.PredictedPerson(i, (3.0 + 2 * i, 0.5), (-0.8, 0.0),
                              times=[0.4 * j for j in range(1, 13)],
                              samples=[[(3.0 + 2 * i - 0.32 * j, 0.5 + 0.05 * k * j)
                                        for j in range(1, 13)] for k in range(3)])
        for i in range(2)]

    def plan(terms):
        return mpteb.Planner("mpteb", params={"mpteb": {"base_planner": "teb"}},
                             terms=terms).plan(request)

    default = plan(None)
    assert default["edges_per_type"].get("predicted_human", 0) > 0
    off = plan({"predicted_human": {"enabled": False}})
    assert "predicted_human" not in off["edges_per_type"]
    on = plan({"personal_space": {"enabled": True}})
    assert on["edges_per_type"].get("personal_space", 0) > 0
    assert "personal_space" not in default["edges_per_type"]
    heavier = plan({"predicted_human": {"weight": 1000.0}})
    assert heavier["cost_per_edge_type"] != default["cost_per_edge_type"]
    # Without params: the default list, personal_space appended.
    alone = mpteb.Planner("mpteb", terms={"personal_space": {"enabled": True}})
    assert alone.plan(request)["edges_per_type"].get("personal_space", 0) > 0


def test_params_list_is_the_tools(tool):
    proc = subprocess.run([str(tool), "params", "--list", "--planner", "mpteb"],
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    docs = mpteb.params_list("mpteb")
    assert len(docs) > 50
    for doc in docs:
        assert doc["key"] in proc.stdout, doc["key"]
    with pytest.raises(mpteb.InputError, match="planner 'x'"):
        mpteb.params_list("x")


def test_planner_and_predictor():
    assert "mpteb" in mpteb.planner_names()
    request = mpteb.PlanRequest.standard_scene()
    assert request.start == (0.0, 0.0, 0.0) and request.goal == (10.0, 0.0, 0.0)
    assert len(request.obstacles) == 5
    planner = mpteb.Planner("teb")
    plan = planner.plan(request)
    assert plan["status"] == "ok" and plan["v"] > 0.0
    band = plan["band"]
    assert band.dtype.names == ("t", "x", "y", "theta", "v", "omega")
    assert band["x"][-1] == pytest.approx(10.0, abs=0.2)
    assert len(planner.time_plans(request, 3)) == 3
    request.start = (float("nan"), 0.0, 0.0)
    with pytest.raises(mpteb.InputError, match="start pose is not finite"):
        planner.plan(request)
    with pytest.raises(mpteb.InputError, match="3 or more vertices"):
        mpteb.Obstacle.polygon([(0, 0), (1, 0)])

    predictor = mpteb.Predictor("cv")
    history = {"id": 7, "positions": [(0.4 * k, 0.0) for k in range(8)],
               "stamps": [0.4 * k for k in range(8)]}
    out = predictor.predict([history], num_samples=2, seed=1)
    forecast = out["people"][0]
    assert forecast["id"] == 7 and forecast["samples"].shape == (2, 12, 2)
    # 1 m/s along +x: 0.4 m per step.
    assert forecast["samples"][0, -1, 0] == pytest.approx(2.8 + 4.8, abs=1e-9)
    with pytest.raises(mpteb.InputError, match="missing key 'stamps'"):
        predictor.predict([{"id": 1, "positions": [(0, 0)]}])


def test_params_dict_includes_files(oncoming, source_dir):
    preset = source_dir / "experiments" / "presets" / "paper_eq8.yaml"
    from_file = mpteb.run_episode(scenario=oncoming, planner="mpteb", seed=1,
                                  params=preset)
    included = mpteb.run_episode(scenario=oncoming, planner="mpteb", seed=1,
                                 params={"include": str(preset)})
    default = mpteb.run_episode(scenario=oncoming, planner="mpteb", seed=1)
    for key in ("total_time_s", "path_length_m", "min_hr_center_m", "linear_jerk"):
        assert included[key] == from_file[key], key
    # The preset is not the default MP-TEB.
    assert any(included[k] != default[k] for k in
               ("total_time_s", "path_length_m", "min_hr_center_m", "linear_jerk"))
    with pytest.raises(mpteb.InputError, match="no_such_preset.yaml"):
        mpteb.run_episode(scenario=oncoming, params={"include": "no_such_preset.yaml"})
