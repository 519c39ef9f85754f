"""A Gymnasium environment over aerowrench.Simulation, when gymnasium is installed (it is not a
dependency of aerowrench: importing this module without it raises ImportError).

Observation: a flat float64 vector of the sensed state in the paper's frames (p_I_m, p_dot_I_mps,
eta_rad, eta_dot_radps: 12 values), the estimator's wrench r (6) and the reference position and
velocity p_I_m, v_I_mps (6) - 24 values, what a controller on the vehicle could know. The
ground truth is in `info["obs"]["truth"]`. Action: (u [N], tau_B [N m]) as 4 values, bounded
by 0..2 m g for u and +-1 N m for tau. Reward: minus the position error norm [m]; terminated
when the run fails, truncated when it reaches its duration.
"""

import gymnasium
import numpy as np

from aerowrench._aerowrench import Simulation

OBSERVATION_SIZE = 24


def flatten(obs):
    """The observation vector of one aerowrench observation dict."""
    s = obs["sensed"]
    ref = obs["reference"]
    return np.concatenate([s["p_I_m"], s["p_dot_I_mps"], s["eta_rad"], s["eta_dot_radps"],
                           obs["estimate"]["wrench_paper"], ref["p_I_m"], ref["v_I_mps"]])


class AerowrenchEnv(gymnasium.Env):
    """reset() / step(action) over one scenario at its control rate."""

    metadata = {"render_modes": []}

    def __init__(self, scenario, max_torque_Nm=1.0):
        self._scenario = scenario
        self._sim = None
        self._max_torque_Nm = max_torque_Nm
        self.observation_space = gymnasium.spaces.Box(-np.inf, np.inf, (OBSERVATION_SIZE,),
                                                      np.float64)
        self.action_space = None  # set by the first reset(): it needs the vehicle's mass

    def reset(self, seed=None, options=None):
        super().reset(seed=seed)
        self._sim = Simulation(self._scenario, seed=seed)
        obs = self._sim.reset()
        u_max = 2.0 * self._sim.nominal_mass_kg * self._sim.gravity_mps2
        t = self._max_torque_Nm
        self.action_space = gymnasium.spaces.Box(np.array([0.0, -t, -t, -t]),
                                                 np.array([u_max, t, t, t]), dtype=np.float64)
        return flatten(obs), {"obs": obs}

    def step(self, action):
        action = np.asarray(action, dtype=np.float64)
        obs, info = self._sim.step((float(action[0]), action[1:4]))
        error = np.linalg.norm(obs["truth"]["p_W_m"] - obs["reference"]["p_W_m"])
        done = info["done"]
        failed = done and info["status"] != "ok"
        info["obs"] = obs
        return flatten(obs), -float(error), failed, done and not failed, info
