"""Errors: a bad scenario raises ScenarioError with the CLI's message; a bad command raises
ValueError naming what was expected; misuse raises, nothing crashes the interpreter."""

import math
import subprocess

import numpy as np
import pytest

import aerowrench


def cli_error(cli, path):
    done = subprocess.run([cli, "run", path, "--out", "/nonexistent/never"], capture_output=True,
                          text=True)
    assert done.returncode == 2
    return done.stderr.strip().removeprefix("error: ")


@pytest.mark.parametrize("name", ["duplicate_key_nested.yaml", "bad_control_period.yaml",
                                  "circle_collinear.yaml", "empty_segments.yaml"])
def test_bad_scenario_raises_the_cli_message(cli, source_dir, name):
    path = str(source_dir / "test" / "bad_input" / "scenario" / name)
    with pytest.raises(aerowrench.ScenarioError) as raised:
        scenario = aerowrench.load_scenario(path)
        aerowrench.run(scenario)  # some inputs are refused when the run is built
    assert str(raised.value) == cli_error(cli, path)
    assert isinstance(raised.value, ValueError)
    assert name in str(raised.value)


def test_bad_override_names_the_key(case_b):
    with pytest.raises(aerowrench.ScenarioError, match="estimator.natural_frequency_radps"):
        aerowrench.load_scenario(case_b, overrides={"estimator.natural_frequency_radps": -1})


def test_missing_file(source_dir):
    with pytest.raises(aerowrench.ScenarioError, match="no_such.yaml"):
        aerowrench.load_scenario(str(source_dir / "no_such.yaml"))


@pytest.fixture
def sim(case_b):
    sim = aerowrench.Simulation(aerowrench.load_scenario(case_b, overrides={"duration_s": 0.3}))
    sim.reset()
    return sim


@pytest.mark.parametrize("command, expected", [
    (np.full(3, 400.0), "rotor_speeds_radps: expected 4 finite rotor speeds"),
    (np.array([400.0, math.nan, 400.0, 400.0]), "entry 1 is nan"),
    (np.array([400.0, -1.0, 400.0, 400.0]), "expected 4 finite rotor speeds >= 0"),
    ((math.nan, np.zeros(3)), "thrust_N: expected a finite number"),
    ((12.0, np.zeros(2)), "torque_B_Nm: expected 3 finite"),
    ((12.0, [0.0, math.inf, 0.0]), "torque_B_Nm: expected 3 finite"),
    ({"wrench_B": np.zeros(5)}, "wrench_B: expected 6 finite"),
    ({"thrust_N": 12.0}, "needs \"torque_B_Nm\""),
    ({"rotor_speed": np.zeros(4)}, "unknown key \"rotor_speed\""),
    ({"servo_targets": [0.1]}, "servo_targets: expected 0 finite"),
    ("fast", "rotor_speeds_radps: expected 4"),
])
def test_bad_command_raises_value_error(sim, command, expected):
    with pytest.raises(ValueError, match=expected.replace("(", r"\(").replace("[", r"\[")):
        sim.step(command)
    obs, info = sim.step()  # the run goes on
    assert info["done"] is False


def test_misuse_raises(case_b):
    sim = aerowrench.Simulation(aerowrench.load_scenario(case_b, overrides={"duration_s": 0.05}))
    with pytest.raises(RuntimeError, match="reset"):
        sim.step()
    sim.reset()
    info = {"done": False}
    while not info["done"]:
        _, info = sim.step()
    with pytest.raises(RuntimeError, match="over"):
        sim.step()
    assert sim.summary()["status"] == "ok"
    sim.reset()  # a second run
    _, info = sim.step()
    assert info["t_s"] == pytest.approx(0.01)
    with pytest.raises(ValueError, match="duration_s"):
        aerowrench.Simulation(sim.scenario, duration_s=-1.0)
