"""A random policy and a PID policy on auv_cosim/DepthChange-v0, and their returns.

    python harness/python/examples/gym_depth.py [--episodes N] [--seed S] [--auv-cosim CMD]

The PID policy is the PidAutopilot's pitch loop written in Python, with the gains
`auv-cosim design pid` places on the plant's linearization at 1.885 m/s: the depth error
gives a pitch reference (theta_ref = -kpd * depth error, clamped), and a PID on the pitch
error, with the pitch rate as its derivative, gives the stern plane (its sign flipped: a
positive plane pitches the nose down). `--auv-cosim` names the command that runs the CLI
(default: `auv-cosim` on PATH, else `cargo run -q -p auv-harness --` in this clone).
"""

import argparse
import os
import re
import shlex
import shutil
import subprocess

import gymnasium
import numpy as np

import auv_cosim.gym  # noqa: F401  (registers auv_cosim/DepthChange-v0)

CLONE = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))
DESIGN = ["design", "pid", "--speed", "1.885", "--sample-time", "0.05"]


def cli(command):
    if command:
        return shlex.split(command)
    if shutil.which("auv-cosim"):
        return ["auv-cosim"]
    return ["cargo", "run", "-q", "-p", "auv-harness", "--"]


def pid_gains(command):
    """The `name = value` lines `auv-cosim design pid` prints, as floats."""
    out = subprocess.run(cli(command) + DESIGN, cwd=CLONE, capture_output=True, text=True,
                         check=True).stdout
    gains = {m[1]: float(m[2]) for m in re.finditer(r"^(\w+) = (\S+)", out, re.M)}
    missing = {"kp_pitch", "ki_pitch", "kpd"} - gains.keys()
    if missing:
        raise SystemExit(f"`auv-cosim {' '.join(DESIGN)}` printed no {', '.join(sorted(missing))}")
    return gains


class PidPolicy:
    def __init__(self, gains, dt, theta_max=0.35, plane_max=np.radians(20)):
        self.g, self.dt, self.theta_max, self.plane_max = gains, dt, theta_max, plane_max
        self.integral = 0.0

    def reset(self):
        self.integral = 0.0

    def __call__(self, obs):
        depth_error, theta, q, _ = (float(x) for x in obs)
        # kpd * (z_ref - z), and the observation is z - z_ref.
        theta_ref = np.clip(-self.g["kpd"] * depth_error, -self.theta_max, self.theta_max)
        e = theta_ref - theta
        self.integral += e * self.dt
        u = self.g["kp_pitch"] * e + self.g["ki_pitch"] * self.integral - self.g.get("kd_pitch", 0.0) * q
        return np.array([np.clip(-u, -self.plane_max, self.plane_max)], dtype=np.float32)


def episode_return(env, policy, seed):
    obs, _ = env.reset(seed=seed)
    total, done = 0.0, False
    while not done:
        obs, reward, terminated, truncated, _ = env.step(policy(obs))
        total += reward
        done = terminated or truncated
    return total


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--episodes", type=int, default=3)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--auv-cosim", default=None, help="the command that runs the CLI")
    args = parser.parse_args()
    env = gymnasium.make("auv_cosim/DepthChange-v0")
    env.action_space.seed(args.seed)
    pid = PidPolicy(pid_gains(args.auv_cosim), env.unwrapped.control_step)
    for k in range(args.episodes):
        seed = args.seed + k
        random_return = episode_return(env, lambda obs: env.action_space.sample(), seed)
        pid.reset()
        pid_return = episode_return(env, pid, seed)
        target = env.unwrapped.target
        print(f"episode {k} (seed {seed}, target {target:.2f} m): "
              f"random return {random_return:.1f}, PID return {pid_return:.1f}")
    env.close()


if __name__ == "__main__":
    main()
