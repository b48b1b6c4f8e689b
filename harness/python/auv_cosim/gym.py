"""Gymnasium environments on `auv_cosim.Session` (needs the `gym` extra:
`pip install "./harness/python[gym]"`).

    import gymnasium
    import auv_cosim.gym  # registers auv_cosim/DepthChange-v0

    env = gymnasium.make("auv_cosim/DepthChange-v0")
    obs, info = env.reset(seed=1)
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())

`CoSimEnv` turns any scenario into an environment: the actions are inputs no connection drives
(or tunable parameters) set before each control step, the observations recorded variables or
probes read after it. `reset` puts every FMU and the master back to the state saved right after
initialization, so an episode is the same to the last bit whatever ran before it.
"""

import math
import os

import gymnasium
import numpy as np
from gymnasium import spaces

from ._session import Session

__all__ = ["CoSimEnv", "DepthChangeEnv"]

DEPTH_CHANGE = os.path.join(os.path.dirname(__file__), "scenarios", "depth_change.toml")


class CoSimEnv(gymnasium.Env):
    """A scenario as a Gymnasium environment.

    scenario: a scenario file (TOML or SSP), run by an `auv_cosim.Session`.
    actions: [(name, low, high), ...]: each an input that no connection drives or a tunable
        parameter, set to the action's element (clipped to [low, high]) before each step.
    observations: [name or (name, low, high), ...]: recorded variables or probes, read after
        each step (bounds default to +-inf).
    reward: reward(observation, action) -> float, after each step.
    control_step: the simulated time of one step [s] (a whole number of the scenario's base
        steps, so that every step is as long).
    episode_time: an episode is truncated after this many seconds (at most the stop time the
        session runs to, which it sets).
    terminate: terminate(observation) -> bool, ends the episode early (default: never; an FMU
        that ends the simulation itself ends it too).
    start_values: as for `auv_cosim.run`.
    """

    metadata = {"render_modes": []}

    def __init__(self, scenario, *, actions, observations, reward, control_step, episode_time,
                 terminate=None, start_values=None):
        if not (control_step > 0 and math.isfinite(control_step)):
            raise ValueError(f"control_step must be a positive number of seconds, got {control_step}")
        if not (episode_time >= control_step and math.isfinite(episode_time)):
            raise ValueError(f"episode_time must be at least control_step, got {episode_time}")
        self.session = Session(scenario, start_values=start_values, stop_time=episode_time)
        self._native = self.session._native
        self._actions = [name for name, _, _ in actions]
        low = np.array([lo for _, lo, _ in actions], dtype=np.float32)
        high = np.array([hi for _, _, hi in actions], dtype=np.float32)
        self.action_space = spaces.Box(low, high, dtype=np.float32)
        self._low, self._high = low.tolist(), high.tolist()
        names, lows, highs = [], [], []
        for o in observations:
            name, lo, hi = (o, -np.inf, np.inf) if isinstance(o, str) else o
            names.append(name)
            lows.append(lo)
            highs.append(hi)
        self._observations = names
        for name in names:
            self._native.get(name)  # KeyError naming it, before any episode
        self.observation_space = spaces.Box(np.array(lows, dtype=np.float32),
                                            np.array(highs, dtype=np.float32), dtype=np.float32)
        self._reward = reward
        self._terminate = terminate
        self.control_step = control_step
        self.episode_time = episode_time
        step = self._native.step
        if abs(control_step / step - round(control_step / step)) > 1e-6:
            raise ValueError(f"control_step {control_step} s is not a multiple of the scenario's step {step} s")
        # One native call per step sets the actions, advances and reads the observations.
        self._native.bind(self._actions, names)
        self._t0 = self._native.time
        self._start = self._native.save()
        self._steps = 0
        self._last = round(episode_time / control_step)

    def _observe(self, values=None):
        """The observation: the named values (`values`, as the session's `control` returned
        them, or read now), as float32."""
        if values is None:
            values = self._native.get(self._observations)
        return np.array(values, dtype=np.float32)

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        self._native.restore(self._start)
        self._steps = 0
        self._on_reset(options)
        return self._observe(), {}

    def _on_reset(self, options):
        """What a subclass changes at each reset (drawn from self.np_random)."""

    def step(self, action):
        # Clipped element by element: numpy's clip costs more than the plant's step.
        values = [min(max(x, lo), hi)
                  for x, lo, hi in zip(np.asarray(action).ravel().tolist(), self._low, self._high)]
        self._steps += 1
        observed, ended, time = self._native.control(
            values, self._t0 + self._steps * self.control_step)
        obs = self._observe(observed)
        reward = float(self._reward(obs, np.array(values, dtype=np.float32)))
        terminated = ended and self._steps < self._last
        if self._terminate is not None:
            terminated = terminated or bool(self._terminate(obs))
        truncated = self._steps >= self._last
        return obs, reward, terminated, truncated, {"time": time}

    def close(self):
        self.session.close()
        super().close()


class DepthChangeEnv(CoSimEnv):
    """auv_cosim/DepthChange-v0: AuvPlant alone at 1500 rpm, from steady flight at 20 m.

    Action: the stern-plane command plant.delta_s_cmd [rad], within +-20 deg.
    Observation: depth error z - z_target [m], pitch theta [rad], pitch rate q [rad/s],
        surge speed u [m/s].
    Reward: -(depth error^2 + plane_weight * command^2) each step.
    Each reset draws a new target depth from the seed: uniform within +-target_range of 20 m.
    Steps of 0.05 s (five base steps of the plant), episodes of 60 s.
    """

    def __init__(self, *, plane_weight=10.0, target_range=10.0, control_step=0.05,
                 episode_time=60.0):
        self.plane_weight = plane_weight
        self.target_range = target_range
        self.start_depth = 20.0
        self.target = self.start_depth
        plane = math.radians(20.0)
        super().__init__(
            DEPTH_CHANGE,
            actions=[("plant.delta_s_cmd", -plane, plane)],
            # Bounds the plant does not reach (so that every observation is in the space).
            observations=[("plant.z", -1000.0, 1000.0), ("plant.theta", -math.pi, math.pi),
                          ("plant.q", -10.0, 10.0), ("plant.u", -10.0, 10.0)],
            reward=self._depth_reward,
            control_step=control_step,
            episode_time=episode_time,
        )

    def _on_reset(self, options):
        r = self.target_range
        self.target = self.start_depth + float(self.np_random.uniform(-r, r))

    def _observe(self, values=None):
        z, theta, q, u = self._native.get(self._observations) if values is None else values
        return np.array([z - self.target, theta, q, u], dtype=np.float32)

    def _depth_reward(self, obs, action):
        e, d = float(obs[0]), float(action[0])
        return -(e * e + self.plane_weight * d * d)


gymnasium.register(
    id="auv_cosim/DepthChange-v0",
    entry_point="auv_cosim.gym:DepthChangeEnv",
    max_episode_steps=1200,
)
