"""aerowrench from Python: scenarios, runs, sweeps and your own controller (docs/python.md).

    import aerowrench
    scenario = aerowrench.load_scenario("experiments/paper/case_b_pendulum.yaml",
                                        overrides={"duration_s": 5})
    summary, log = aerowrench.run(scenario)          # the passivity controller
    sim = aerowrench.Simulation(scenario, seed=3)
    obs = sim.reset()
    obs, info = sim.step((thrust_N, torque_B_Nm))    # your command, one control period
"""

from aerowrench._aerowrench import (  # noqa: F401  (the public API)
    Scenario,
    ScenarioError,
    Simulation,
    batch,
    load_scenario,
    run,
)
from aerowrench.data import data_dir, data_path  # noqa: F401

__all__ = [
    "Scenario",
    "ScenarioError",
    "Simulation",
    "batch",
    "data_dir",
    "data_path",
    "load_scenario",
    "run",
]
