"""The Gymnasium environment, when gymnasium is installed (it is not on Debian 12)."""

import numpy as np
import pytest

import aerowrench

try:
    from aerowrench import gym_env
except ImportError as missing:
    pytest.skip(f"gymnasium not installed ({missing})", allow_module_level=True)


def test_env_reset_and_step(case_b):
    env = gym_env.AerowrenchEnv(aerowrench.load_scenario(case_b, overrides={"duration_s": 0.2}))
    obs, _ = env.reset(seed=1)
    assert obs.shape == env.observation_space.shape
    hover = np.array([env._sim.nominal_mass_kg * env._sim.gravity_mps2, 0.0, 0.0, 0.0])
    assert env.action_space.contains(hover)
    steps, truncated = 0, False
    while not truncated:
        obs, reward, terminated, truncated, _ = env.step(hover)
        assert not terminated and reward <= 0.0
        steps += 1
    assert steps == 20
