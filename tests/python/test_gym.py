"""auv_cosim.gym: the registered auv_cosim/DepthChange-v0 passes Gymnasium's env checker,
reset(seed=...) gives the same episode to the last bit, each reset draws a new target from the
seed, and the example's PID policy beats a random one."""
import subprocess
import sys

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import auv_cosim.gym
from conftest import ROOT, auv_cosim_cli

ENV = "auv_cosim/DepthChange-v0"


def test_depth_change_passes_the_env_checker():
    env = gymnasium.make(ENV)
    try:
        check_env(env.unwrapped, skip_render_check=True)
        assert env.spec.max_episode_steps == 1200
        assert env.action_space.shape == (1,) and env.observation_space.shape == (4,)
    finally:
        env.close()


def episode(env, seed, actions):
    obs, _ = env.reset(seed=seed)
    trace = [obs]
    rewards = []
    for a in actions:
        obs, reward, terminated, truncated, _ = env.step(a)
        trace.append(obs)
        rewards.append(reward)
        if terminated or truncated:
            break
    return np.array(trace), np.array(rewards), terminated, truncated


def test_reset_with_a_seed_gives_the_same_episode_and_seeds_draw_targets():
    env = gymnasium.make(ENV)
    try:
        actions = np.random.default_rng(3).uniform(-0.3, 0.3, size=(1200, 1)).astype(np.float32)
        obs_a, rew_a, terminated, truncated = episode(env, 7, actions)
        target_a = env.unwrapped.target
        assert truncated and not terminated and len(rew_a) == 1200
        assert env.unwrapped.session.time == 60.0
        episode(env, 8, actions[:100])  # something else in between
        target_b = env.unwrapped.target
        obs_b, rew_b, _, _ = episode(env, 7, actions)
        assert env.unwrapped.target == target_a != target_b
        assert 10.0 <= target_a <= 30.0 and 10.0 <= target_b <= 30.0
        assert obs_a.tobytes() == obs_b.tobytes() and rew_a.tobytes() == rew_b.tobytes()
        # The observation is what the plant does: the first is the depth error from 20 m at rest.
        assert obs_a[0, 0] == np.float32(20.0 - target_a)
        assert obs_a[0, 3] == np.float32(1.885)
    finally:
        env.close()


def test_cosim_env_names_a_bad_observation_or_control_step():
    with pytest.raises(KeyError, match="plant.nosuch"):
        auv_cosim.gym.CoSimEnv(auv_cosim.gym.DEPTH_CHANGE, actions=[("plant.delta_s_cmd", -0.3, 0.3)],
                               observations=["plant.nosuch"], reward=lambda o, a: 0.0,
                               control_step=0.05, episode_time=1.0)
    with pytest.raises(ValueError, match="not a multiple of the scenario's step"):
        auv_cosim.gym.CoSimEnv(auv_cosim.gym.DEPTH_CHANGE, actions=[("plant.delta_s_cmd", -0.3, 0.3)],
                               observations=["plant.z"], reward=lambda o, a: 0.0,
                               control_step=0.015, episode_time=1.0)


def test_the_example_prints_a_pid_return_above_the_random_one():
    out = subprocess.run([sys.executable, str(ROOT / "harness/python/examples/gym_depth.py"),
                          "--episodes", "1", "--auv-cosim", auv_cosim_cli()],
                         capture_output=True, text=True, cwd=ROOT)
    assert out.returncode == 0, out.stderr
    line = out.stdout.strip().splitlines()[-1]
    random_return = float(line.split("random return ")[1].split(",")[0])
    pid_return = float(line.split("PID return ")[1])
    assert pid_return > random_return, line
