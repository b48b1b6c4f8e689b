"""Environment steps per second: auv_cosim/DepthChange-v0 (the AuvPlant FMU through
auv_cosim.Session) beside the same environment over a vehicle model written in pure Python in
the style of PythonVehicleSimulator (numpy 6-DOF: mass and added mass, Coriolis, damping,
cross-flow drag, restoring forces, Euler integration, one call per base step), both through
gymnasium.make's wrappers, at a 0.05 s control step (five base steps of 0.01 s).

    python tests/bench/gym_steps.py [--steps N] [--repeats R]

Prints the CPU, each environment's median steps per second over R runs (per wall-clock second
and per second of the process's CPU time, which a loaded machine inflates less) and their
ratio; the figures are of this machine under its load at the time, measured in one process,
side by side.
"""

import argparse
import math
import statistics
import time

import gymnasium
import numpy as np
from gymnasium import spaces

import auv_cosim.gym  # noqa: F401  (registers auv_cosim/DepthChange-v0)
from compare import machine  # this directory's dive benchmark: CPU, cores, load


# --- a PythonVehicleSimulator-style model (its gnc.py helpers and a vehicle class) ----------

def Smtrx(a):
    return np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])


def Hmtrx(r):
    H = np.identity(6)
    H[0:3, 3:6] = Smtrx(r).T
    return H


def m2c(M, nu):
    M = 0.5 * (M + M.T)
    nu1, nu2 = nu[0:3], nu[3:6]
    dt_dnu1 = M[0:3, 0:3] @ nu1 + M[0:3, 3:6] @ nu2
    dt_dnu2 = M[3:6, 0:3] @ nu1 + M[3:6, 3:6] @ nu2
    C = np.zeros((6, 6))
    C[0:3, 3:6] = -Smtrx(dt_dnu1)
    C[3:6, 0:3] = -Smtrx(dt_dnu1)
    C[3:6, 3:6] = -Smtrx(dt_dnu2)
    return C


def gvect(W, B, theta, phi, r_bg, r_bb):
    sth, cth = math.sin(theta), math.cos(theta)
    sphi, cphi = math.sin(phi), math.cos(phi)
    return np.array([
        (W - B) * sth,
        -(W - B) * cth * sphi,
        -(W - B) * cth * cphi,
        -(r_bg[1] * W - r_bb[1] * B) * cth * cphi + (r_bg[2] * W - r_bb[2] * B) * cth * sphi,
        (r_bg[2] * W - r_bb[2] * B) * sth + (r_bg[0] * W - r_bb[0] * B) * cth * cphi,
        -(r_bg[0] * W - r_bb[0] * B) * cth * sphi - (r_bg[1] * W - r_bb[1] * B) * sth,
    ])


def crossFlowDrag(L, B, T, nu_r):
    rho, Cd_2D, n = 1026, 0.8, 20
    dx = L / n
    Yh = Nh = 0.0
    for xL in np.arange(-L / 2, L / 2, dx):
        v_r, r = nu_r[1], nu_r[5]
        U_h = abs(v_r + xL * r) * (v_r + xL * r)
        Yh -= 0.5 * rho * T * Cd_2D * U_h * dx
        Nh -= 0.5 * rho * T * Cd_2D * xL * U_h * dx
    return np.array([0, Yh, 0, 0, 0, Nh])


def Rzyx(phi, theta, psi):
    cphi, sphi = math.cos(phi), math.sin(phi)
    cth, sth = math.cos(theta), math.sin(theta)
    cpsi, spsi = math.cos(psi), math.sin(psi)
    return np.array([
        [cpsi * cth, -spsi * cphi + cpsi * sth * sphi, spsi * sphi + cpsi * cphi * sth],
        [spsi * cth, cpsi * cphi + sphi * sth * spsi, -cpsi * sphi + sth * spsi * cphi],
        [-sth, cth * sphi, cth * cphi]])


def Tzyx(phi, theta):
    sphi, cphi = math.sin(phi), math.cos(phi)
    cth, tth = math.cos(theta), math.tan(theta)
    return np.array([[1, sphi * tth, cphi * tth], [0, cphi, -sphi], [0, sphi / cth, cphi / cth]])


def attitudeEuler(eta, nu, h):
    p_dot = Rzyx(eta[3], eta[4], eta[5]) @ nu[0:3]
    v_dot = Tzyx(eta[3], eta[4]) @ nu[3:6]
    eta[0:3] = eta[0:3] + h * p_dot
    eta[3:6] = eta[3:6] + h * v_dot
    return eta


class Torpedo:
    """A 5.3 m, 1500 rpm torpedo-shaped AUV in PythonVehicleSimulator's style: `dynamics`
    takes eta, nu, the actuators and the commands and returns the next nu and actuators."""

    def __init__(self):
        self.L, self.diam = 5.3, 0.53
        m, g, rho = 1600.0, 9.81, 1026.0
        self.W = m * g
        self.B = self.W * 1.0
        self.r_bg = np.array([0, 0, 0.03])
        self.r_bb = np.array([0, 0, 0])
        a, b = self.L / 2, self.diam / 2
        Ix, Iy = 0.4 * m * b * b, m * (self.L ** 2) / 20
        MRB_CG = np.diag([m, m, m, Ix, Iy, Iy])
        H = Hmtrx(self.r_bg)
        self.MRB = H.T @ MRB_CG @ H
        e = math.sqrt(1 - (b / a) ** 2)
        alpha = (1 - e ** 2) / (e ** 3) * (math.log((1 + e) / (1 - e)) - 2 * e)
        beta = 1 / (e ** 2) - (1 - e ** 2) / (2 * e ** 3) * math.log((1 + e) / (1 - e))
        k1, k2 = alpha / (2 - alpha), beta / (2 - beta)
        self.MA = np.diag([m * k1, m * k2, m * k2, 0, 0.1 * Iy, 0.1 * Iy])
        self.M = self.MRB + self.MA
        self.Minv = np.linalg.inv(self.M)
        self.D = np.diag([20.0, 200.0, 200.0, 50.0, 500.0, 500.0])
        self.rho, self.S = rho, 0.7 * self.L * self.diam
        self.CL_s, self.x_s = 4.0 * 0.3, -0.45 * self.L
        self.T_s, self.T_n = 0.1, 0.5  # actuator time constants [s]
        self.delta_max = math.radians(20)
        self.k_prop = 1.6e-3  # thrust [N] per rpm^2 * ... chosen for about 1.9 m/s at 1500 rpm

    def dynamics(self, eta, nu, u_actual, u_control, h):
        delta_s, n = u_actual
        U = math.sqrt(nu[0] ** 2 + nu[1] ** 2 + nu[2] ** 2)
        C = m2c(self.M, nu)
        tau_liftdrag = np.zeros(6)
        w_s = nu[2] - self.x_s * nu[4]
        F_s = -0.5 * self.rho * self.S * 0.05 * self.CL_s * U * (w_s + U * delta_s)
        tau_liftdrag[2] = F_s
        tau_liftdrag[4] = -self.x_s * F_s
        tau_crossflow = crossFlowDrag(self.L, self.diam, self.diam, nu)
        thrust = self.k_prop * n * abs(n) / 1500.0 * 0.45
        quad = np.array([30.0 * nu[0] * abs(nu[0]), 0, 0, 0, 0, 0])
        tau = np.array([thrust, 0, 0, 0, 0, 0])
        g = gvect(self.W, self.B, eta[4], eta[3], self.r_bg, self.r_bb)
        nu_dot = self.Minv @ (tau + tau_liftdrag + tau_crossflow - quad - C @ nu - self.D @ nu - g)
        delta_s_dot = (np.clip(u_control[0], -self.delta_max, self.delta_max) - delta_s) / self.T_s
        n_dot = (u_control[1] - n) / self.T_n
        nu = nu + h * nu_dot
        u_actual = np.array([delta_s + h * delta_s_dot, n + h * n_dot])
        return nu, u_actual


class PythonDepthChange(gymnasium.Env):
    """DepthChange-v0's observation, action, reward and reset over `Torpedo`, stepped in
    Python: five `dynamics` calls of 0.01 s per 0.05 s step."""

    metadata = {"render_modes": []}

    def __init__(self):
        self.vehicle = Torpedo()
        plane = math.radians(20.0)
        self.action_space = spaces.Box(np.float32([-plane]), np.float32([plane]), dtype=np.float32)
        self.observation_space = spaces.Box(-np.inf, np.inf, shape=(4,), dtype=np.float32)
        self.h, self.substeps, self.plane_weight = 0.01, 5, 10.0

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        self.eta = np.array([0, 0, 20.0, 0, 0, 0])
        self.nu = np.array([1.885, 0, 0, 0, 0, 0])
        self.u_actual = np.array([0.0, 1500.0])
        self.target = 20.0 + float(self.np_random.uniform(-10, 10))
        self.t = 0.0
        return self._obs(), {}

    def _obs(self):
        return np.array([self.eta[2] - self.target, self.eta[4], self.nu[4], self.nu[0]],
                        dtype=np.float32)

    def step(self, action):
        action = np.clip(np.asarray(action, dtype=np.float32), self.action_space.low,
                         self.action_space.high)
        u_control = np.array([float(action[0]), 1500.0])
        for _ in range(self.substeps):
            self.nu, self.u_actual = self.vehicle.dynamics(self.eta, self.nu, self.u_actual,
                                                           u_control, self.h)
            self.eta = attitudeEuler(self.eta, self.nu, self.h)
        self.t += self.substeps * self.h
        obs = self._obs()
        e, d = float(obs[0]), float(action[0])
        return obs, -(e * e + self.plane_weight * d * d), False, False, {}


gymnasium.register(id="bench/PythonDepthChange-v0", entry_point=PythonDepthChange,
                   max_episode_steps=1200)


def steps_per_second(env_id, steps):
    """Steps per second of `steps` environment steps (resetting at each episode's end) with
    a fixed sequence of random actions."""
    env = gymnasium.make(env_id)
    rng = np.random.default_rng(0)
    actions = rng.uniform(-0.3, 0.3, size=(steps, 1)).astype(np.float32)
    env.reset(seed=0)
    start, cpu = time.perf_counter(), time.process_time()
    for a in actions:
        _, _, terminated, truncated, _ = env.step(a)
        if terminated or truncated:
            env.reset()
    wall, cpu = time.perf_counter() - start, time.process_time() - cpu
    env.close()
    return steps / wall, steps / cpu


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--steps", type=int, default=24000)
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    fmu, python = [], []
    for _ in range(args.repeats):
        fmu.append(steps_per_second("auv_cosim/DepthChange-v0", args.steps))
        python.append(steps_per_second("bench/PythonDepthChange-v0", max(args.steps // 20, 200)))
    print(f"machine: {machine()}, numpy {np.__version__}, gymnasium {gymnasium.__version__}")
    print(f"steps per second, median of {args.repeats} runs: per wall-clock second "
          f"(per second of this process's CPU time)")
    medians = []
    for label, runs in [("auv_cosim/DepthChange-v0 (AuvPlant FMU)", fmu),
                        ("the same loop over the pure-Python model", python)]:
        wall = statistics.median(r[0] for r in runs)
        cpu = statistics.median(r[1] for r in runs)
        medians.append((wall, cpu))
        print(f"  {label}: {wall:,.0f} ({cpu:,.0f})")
    (fw, fc), (pw, pc) = medians
    print(f"ratio: {fw / pw:.1f}x ({fc / pc:.1f}x)")

if __name__ == "__main__":
    main()
