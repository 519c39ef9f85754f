"""Simulation step by step: the built-in controller reproduces run() bit for bit; a user's
hover controller holds its position; the observation's fields."""

import numpy as np

import aerowrench
from pd_controller import PDController


def hover_overrides(duration_s):
    return {"duration_s": duration_s,
            "trajectory.segments": "[{type: hover, duration_s: %g, label: hold}]" % duration_s,
            "metrics.from_segment": "hold", "metrics.to_segment": "hold"}


def fly(sim, controller=None):
    obs = sim.reset()
    info = {"done": False}
    while not info["done"]:
        obs, info = sim.step(None if controller is None else controller(obs))
    return info


def test_builtin_controller_step_by_step_is_run_bit_for_bit(case_b):
    scenario = aerowrench.load_scenario(case_b, overrides={"duration_s": 3.0, "seed": 5})
    summary, log = aerowrench.run(scenario)
    sim = aerowrench.Simulation(scenario)
    info = fly(sim)
    stepped = sim.log()
    assert info["status"] == "ok"
    assert list(stepped) == list(log)
    assert len(stepped["t_s"]) == 300
    for name in log:
        np.testing.assert_array_equal(stepped[name], log[name], err_msg=name)
    stepped_summary = info["summary"]
    for key in ("wall_time_s", "real_time_factor", "controller_handoff"):  # how, not what
        del summary[key], stepped_summary[key]
    assert repr(stepped_summary) == repr(summary)  # repr: NaN equals NaN
    assert sim.summary() is not None


def test_seed_argument_replaces_the_scenarios(case_b):
    scenario = aerowrench.load_scenario(case_b, overrides={"duration_s": 1.0})
    scenario.seed = 9
    _, log = aerowrench.run(scenario)
    scenario.seed = 1
    sim = aerowrench.Simulation(scenario, seed=9)
    fly(sim)
    np.testing.assert_array_equal(sim.log()["f_hat_z_W_N"], log["f_hat_z_W_N"])


def test_python_hover_controller_holds_within_2_cm(case_a):
    scenario = aerowrench.load_scenario(case_a, overrides=hover_overrides(8.0))
    sim = aerowrench.Simulation(scenario)
    info = fly(sim, PDController.for_simulation(sim))
    assert info["status"] == "ok"
    log = sim.log()
    settled = log["t_s"] >= 3.0
    error = log["e_p_norm_m"][settled]
    assert error.size == 500
    assert error.max() < 0.02, error.max()


def test_hover_without_the_estimate_drifts_off(case_a):
    """The same PD without f_hat: the mismatch (added mass, weaker rotors) pulls it down."""
    scenario = aerowrench.load_scenario(case_a, overrides=hover_overrides(8.0))
    sim = aerowrench.Simulation(scenario)
    fly(sim, PDController.for_simulation(sim, use_estimate=False))
    log = sim.log()
    assert np.mean(log["e_p_norm_m"][log["t_s"] >= 3.0]) > 0.05


def test_rotor_speed_command_is_applied_after_the_delay(case_b):
    scenario = aerowrench.load_scenario(case_b, overrides={"duration_s": 0.5})
    sim = aerowrench.Simulation(scenario)
    obs = sim.reset()
    hover = obs["truth"]["rotor_speeds_radps"]
    assert hover.shape == (sim.rotor_count,)
    command = np.full(sim.rotor_count, 400.0)
    for _ in range(10):
        obs, info = sim.step(command)
    log = sim.log()
    rows_with_command = log["rotor_cmd_1_radps"][sim.delay_periods:]
    np.testing.assert_array_equal(rows_with_command, 400.0)
    assert np.all(obs["truth"]["rotor_speeds_radps"] < hover)


def test_observation_fields(case_b):
    scenario = aerowrench.load_scenario(case_b, overrides={"duration_s": 0.5})
    sim = aerowrench.Simulation(scenario)
    obs = sim.reset()
    assert obs["t_s"] == 0.0 and obs["period_index"] == 0
    for part in ("sensed", "truth"):
        for key, size in (("p_W_m", 3), ("v_W_mps", 3), ("q_W_B_wxyz", 4), ("omega_W_radps", 3),
                          ("p_I_m", 3), ("p_dot_I_mps", 3), ("eta_rad", 3),
                          ("eta_dot_radps", 3), ("omega_B_radps", 3)):
            assert obs[part][key].shape == (size,), (part, key)
    # Paper frames: z down.
    np.testing.assert_allclose(obs["truth"]["p_I_m"][2], -obs["truth"]["p_W_m"][2])
    assert obs["estimate"]["wrench_paper"].shape == (6,)
    obs, info = sim.step()
    assert obs["t_s"] == sim.period_s and info["done"] is False
    assert np.isfinite(obs["estimate"]["f_hat_W_N"]).all()


def test_thrust_torque_and_wrench_commands_agree(case_b):
    """(u, tau) through the allocation and the wrench [0 0 -u tau] through the pseudo-inverse
    give the same rotor speeds for the upright Pelican."""
    scenario = aerowrench.load_scenario(case_b, overrides={"duration_s": 0.2})
    logs = []
    for make in (lambda u, t: (u, t),
                 lambda u, t: {"wrench_B": np.concatenate([[0.0, 0.0, -u], t])}):
        sim = aerowrench.Simulation(scenario)
        sim.reset()
        for _ in range(5):
            sim.step(make(12.0, np.array([0.01, -0.02, 0.003])))
        logs.append(sim.log())
    np.testing.assert_allclose(logs[0]["rotor_cmd_1_radps"], logs[1]["rotor_cmd_1_radps"],
                               rtol=1e-9)
