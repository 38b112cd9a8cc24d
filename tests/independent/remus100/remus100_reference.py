#!/usr/bin/env python3
"""An independent implementation of the REMUS 100 forward model, for the crate's tests.

Written from the model's specification (docs/remus100.md: Fossen 2021, section 8.4.2, with the
propeller of Allen, Vorus and Prestero 2000) without the crate's code: plain NumPy in matrix form
(full 6x6 Coriolis matrices, H-matrix transforms, numpy.linalg.solve for the accelerations),
fixed-step RK4 with the commands held over each step (sampled at the step's start).

    python3 tests/independent/remus100/remus100_reference.py            # rewrite the CSVs beside it
    python3 tests/independent/remus100/remus100_reference.py --out DIR  # write them elsewhere

The manoeuvres (commands, current, settings, duration) are in manoeuvres.json beside this file;
each gives a CSV of the 15 states (n_actual in rad/s) every 0.1 s from RK4 with h = 0.01 s.
"""
import argparse
import json
import math
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
DEG = math.pi / 180.0
RPM = 2.0 * math.pi / 60.0

DEFAULTS = dict(
    rho=1026.0, g=9.81, L=1.6, diam=0.19, xg=0.0, yg=0.0, zg=0.02, xb=0.0, yb=0.0, zb=0.0,
    Cd=0.42, S_fin=0.00665, CL_delta_r=0.5, CL_delta_s=0.7, T_surge=20.0, T_sway=20.0,
    T_heave=20.0, zeta_roll=0.3, zeta_pitch=0.8, T_yaw=1.0, delta_max=15.0 * DEG,
    n_max_rpm=1525.0, T_delta=0.1, T_n=1.0, D_prop=0.14, t_prop=0.1, wake=0.944,
    Ja_max=0.6632, KT_0=0.4566, KQ_0=0.0700, KT_max=0.1798, KQ_max=0.0312,
    V_c=0.0, beta_c=0.0,
)

HOERNER_X = [0.0109, 0.1766, 0.3530, 0.4519, 0.4728, 0.4929, 0.4933, 0.5585, 0.6464, 0.8336,
             0.9880, 1.3081, 1.6392, 1.8600, 2.3129, 2.6000, 3.0088, 3.4508, 3.7379, 4.0031]
HOERNER_CD = [1.9661, 1.9657, 1.8976, 1.7872, 1.5837, 1.2786, 1.2108, 1.0836, 0.9986, 0.8796,
              0.8284, 0.7599, 0.6914, 0.6571, 0.6307, 0.5962, 0.5868, 0.5859, 0.5599, 0.5593]


def S(a):
    """Skew matrix: S(a) @ c == cross(a, c)."""
    return np.array([[0.0, -a[2], a[1]], [a[2], 0.0, -a[0]], [-a[1], a[0], 0.0]])


def H(r):
    out = np.eye(6)
    out[0:3, 3:6] = S(r).T
    return out


def m2c(M, nu):
    """Coriolis-centripetal matrix of a (symmetrised) 6x6 mass matrix."""
    M = 0.5 * (M + M.T)
    t1 = M[0:3, 0:3] @ nu[0:3] + M[0:3, 3:6] @ nu[3:6]
    t2 = M[3:6, 0:3] @ nu[0:3] + M[3:6, 3:6] @ nu[3:6]
    C = np.zeros((6, 6))
    C[0:3, 3:6] = -S(t1)
    C[3:6, 0:3] = -S(t1)
    C[3:6, 3:6] = -S(t2)
    return C


def Rzyx(phi, theta, psi):
    cf, sf, ct, st, cp, sp = (math.cos(phi), math.sin(phi), math.cos(theta), math.sin(theta),
                              math.cos(psi), math.sin(psi))
    return np.array([
        [cp * ct, -sp * cf + cp * st * sf, sp * sf + cp * cf * st],
        [sp * ct, cp * cf + sf * st * sp, -cp * sf + st * sp * cf],
        [-st, ct * sf, ct * cf]])


def Tzyx(phi, theta):
    cf, sf, ct, st = math.cos(phi), math.sin(phi), math.cos(theta), math.sin(theta)
    return np.array([[1.0, sf * st / ct, cf * st / ct], [0.0, cf, -sf], [0.0, sf / ct, cf / ct]])


class Remus100:
    def __init__(self, **settings):
        p = dict(DEFAULTS)
        p.update(settings)
        self.p = p
        a, b = p["L"] / 2, p["diam"] / 2
        self.a = a
        self.S = 0.7 * p["L"] * p["diam"]
        self.CD_0 = p["Cd"] * math.pi * b ** 2 / self.S
        m = 4.0 / 3.0 * math.pi * p["rho"] * a * b ** 2
        Ix = 2.0 / 5.0 * m * b ** 2
        Iy = 1.0 / 5.0 * m * (a ** 2 + b ** 2)
        self.W = m * p["g"]
        self.r_bg = np.array([p["xg"], p["yg"], p["zg"]])
        self.r_bb = np.array([p["xb"], p["yb"], p["zb"]])
        MRB_CG = np.diag([m, m, m, Ix, Iy, Iy])
        Hg = H(self.r_bg)
        self.MRB = Hg.T @ MRB_CG @ Hg
        e = math.sqrt(1.0 - (b / a) ** 2)
        lg = math.log((1 + e) / (1 - e))
        alpha_0 = 2 * (1 - e ** 2) / e ** 3 * (0.5 * lg - e)
        beta_0 = 1 / e ** 2 - (1 - e ** 2) / (2 * e ** 3) * lg
        k1 = alpha_0 / (2 - alpha_0)
        k2 = beta_0 / (2 - beta_0)
        kp = e ** 4 * (beta_0 - alpha_0) / ((2 - e ** 2) * (2 * e ** 2 - (2 - e ** 2) * (beta_0 - alpha_0)))
        self.MA = np.diag([m * k1, m * k2, m * k2, 0.3 * Ix, kp * Iy, kp * Iy])
        self.M = self.MRB + self.MA
        zgb = self.r_bg[2] - self.r_bb[2]
        w_roll = math.sqrt(self.W * zgb / self.M[3][3])
        w_pitch = math.sqrt(self.W * zgb / self.M[4][4])
        self.D_lin = np.array([
            self.M[0][0] / p["T_surge"], self.M[1][1] / p["T_sway"], self.M[2][2] / p["T_heave"],
            self.M[3][3] * 2 * p["zeta_roll"] * w_roll, self.M[4][4] * 2 * p["zeta_pitch"] * w_pitch,
            self.M[5][5] / p["T_yaw"]])
        self.A_fin = 2 * p["S_fin"]
        self.Cd_2D = float(np.interp(p["diam"] / (2 * p["diam"]), HOERNER_X, HOERNER_CD))
        self.n_max = p["n_max_rpm"] * RPM

    def derivative(self, x, cmd):
        p = self.p
        nu = x[0:6]
        phi, theta, psi = x[9], x[10], x[11]
        # current
        u_c = p["V_c"] * math.cos(p["beta_c"] - psi)
        v_c = p["V_c"] * math.sin(p["beta_c"] - psi)
        nu_c = np.array([u_c, v_c, 0, 0, 0, 0])
        Dnu_c = np.array([nu[5] * v_c, -nu[5] * u_c, 0, 0, 0, 0])
        nu_r = nu - nu_c
        alpha = math.atan2(nu_r[2], nu_r[0])
        U = np.linalg.norm(nu[0:3])
        U_r = np.linalg.norm(nu_r[0:3])
        U_rh = math.hypot(nu_r[0], nu_r[1])
        U_rv = math.hypot(nu_r[0], nu_r[2])
        # applied actuators
        lim = [p["delta_max"], p["delta_max"], self.n_max]
        act = [max(-l, min(l, v)) for v, l in zip(x[12:15], lim)]
        dr, ds, n = act
        # propeller (rpm -> rps)
        n_rps = n / RPM / 60.0
        Va = p["wake"] * U
        rho, D = p["rho"], p["D_prop"]
        if n_rps > 0:
            X_prop = rho * D ** 4 * (p["KT_0"] * abs(n_rps) * n_rps
                                     + (p["KT_max"] - p["KT_0"]) / p["Ja_max"] * (Va / D) * abs(n_rps))
            K_prop = rho * D ** 5 * (p["KQ_0"] * abs(n_rps) * n_rps
                                     + (p["KQ_max"] - p["KQ_0"]) / p["Ja_max"] * (Va / D) * abs(n_rps))
        else:
            X_prop = rho * D ** 4 * p["KT_0"] * abs(n_rps) * n_rps
            K_prop = rho * D ** 5 * p["KQ_0"] * abs(n_rps) * n_rps
        # Coriolis
        CRB = m2c(self.MRB, nu_r)
        CA = m2c(self.MA, nu_r)
        for i, j in [(4, 0), (0, 4), (4, 2), (2, 4), (5, 0), (0, 5), (5, 1), (1, 5)]:
            CA[i][j] = 0.0
        C = CRB + CA
        Dm = np.diag(self.D_lin)
        Dm[0][0] *= math.exp(-3 * U_r)
        Dm[1][1] *= math.exp(-3 * U_r)
        # hull lift and drag
        AR = p["diam"] ** 2 / self.S
        CL_alpha = math.pi * AR / (1 + math.sqrt(1 + (AR / 2) ** 2))
        CL = CL_alpha * alpha
        CD = self.CD_0 + CL ** 2 / (math.pi * 0.7 * AR)
        F_drag = 0.5 * rho * U_r ** 2 * self.S * CD
        F_lift = 0.5 * rho * U_r ** 2 * self.S * CL
        tau_ld = np.array([math.cos(alpha) * -F_drag + math.sin(alpha) * F_lift, 0.0,
                           -math.sin(alpha) * F_drag - math.cos(alpha) * F_lift, 0.0, 0.0, 0.0])
        # cross-flow drag
        dx = p["L"] / 20
        Y_h = 0.0
        N_h = 0.0
        for xL in np.arange(-p["L"] / 2, p["L"] / 2 + dx / 2, dx):
            Ucf = abs(nu_r[1] + xL * nu_r[5]) * (nu_r[1] + xL * nu_r[5])
            Y_h -= 0.5 * rho * p["diam"] * self.Cd_2D * Ucf * dx
            N_h -= 0.5 * rho * p["diam"] * self.Cd_2D * xL * Ucf * dx
        tau_cf = np.array([0.0, Y_h, 0.0, 0.0, 0.0, N_h])
        # restoring (W = B)
        W = B = self.W
        xg, yg, zg = self.r_bg
        xb, yb, zb = self.r_bb
        sth, cth, sph, cph = math.sin(theta), math.cos(theta), math.sin(phi), math.cos(phi)
        g = np.array([
            (W - B) * sth,
            -(W - B) * cth * sph,
            -(W - B) * cth * cph,
            -(yg * W - yb * B) * cth * cph + (zg * W - zb * B) * cth * sph,
            (zg * W - zb * B) * sth + (xg * W - xb * B) * cth * cph,
            -(xg * W - xb * B) * cth * sph - (yg * W - yb * B) * sth])
        # fins at x = -a
        x_r = x_s = -self.a
        X_r = -0.5 * rho * U_rh ** 2 * self.A_fin * p["CL_delta_r"] * dr ** 2
        X_s = -0.5 * rho * U_rv ** 2 * self.A_fin * p["CL_delta_s"] * ds ** 2
        Y_r = -0.5 * rho * U_rh ** 2 * self.A_fin * p["CL_delta_r"] * dr
        Z_s = -0.5 * rho * U_rv ** 2 * self.A_fin * p["CL_delta_s"] * ds
        tau = np.array([(1 - p["t_prop"]) * X_prop + X_r + X_s, Y_r, Z_s, K_prop / 10,
                        -x_s * Z_s, x_r * Y_r])
        rhs = tau + tau_ld + tau_cf - (C + Dm) @ nu_r - g
        nu_dot = Dnu_c + np.linalg.solve(self.M, rhs)
        pos_dot = Rzyx(phi, theta, psi) @ nu[0:3]
        ang_dot = Tzyx(phi, theta) @ nu[3:6]
        # actuator lags, held at a limit while pushed outwards
        T = [p["T_delta"], p["T_delta"], p["T_n"]]
        act_dot = []
        for j in range(3):
            rate = (cmd[j] - act[j]) / T[j]
            s = x[12 + j]
            if (s >= lim[j] and rate > 0) or (s <= -lim[j] and rate < 0):
                rate = 0.0
            act_dot.append(rate)
        return np.concatenate([nu_dot, pos_dot, ang_dot, act_dot])


def command_at(rows, t):
    """The command row in force at grid time t (a row holds from its own time):
    delta_r_c [rad], delta_s_c [rad], n_c [rad/s]."""
    current = rows[0]
    for row in rows:
        if row[0] <= t + 1e-9 * max(abs(t), 1.0):
            current = row
    _, dr, ds, n_rpm = current
    return (dr * DEG, ds * DEG, n_rpm * RPM)


def run(spec, **overrides):
    """(times, states) every 0.1 s of one manoeuvre of manoeuvres.json."""
    settings = dict(spec.get("settings", {}))
    if "current" in spec:
        settings["V_c"] = spec["current"][0]
        settings["beta_c"] = spec["current"][1] * DEG
    settings.update(overrides)
    model = Remus100(**settings)
    h, interval, stop = 0.01, 0.1, spec["stop"]
    per_row = round(interval / h)
    x = np.zeros(15)
    x[0] = spec.get("u0", 0.0)
    x[14] = spec.get("n0_rpm", 0.0) * RPM
    times, states = [0.0], [x.copy()]
    for k in range(round(stop / h)):
        cmd = command_at(spec["commands"], k * h)
        k1 = model.derivative(x, cmd)
        k2 = model.derivative(x + h / 2 * k1, cmd)
        k3 = model.derivative(x + h / 2 * k2, cmd)
        k4 = model.derivative(x + h * k3, cmd)
        x = x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        if (k + 1) % per_row == 0:
            times.append((k + 1) * h)
            states.append(x.copy())
    return times, states


NAMES = ["u", "v", "w", "p", "q", "r", "x", "y", "z", "phi", "theta", "psi",
         "delta_r_actual", "delta_s_actual", "n_actual"]


def write_csv(path, times, states):
    with open(path, "w") as f:
        f.write("time," + ",".join(NAMES) + "\n")
        for t, x in zip(times, states):
            f.write(f"{t:.2f}," + ",".join(repr(float(v)) for v in x) + "\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=HERE, help="folder for the CSVs (default: beside this file)")
    args = ap.parse_args()
    spec = json.loads((HERE / "manoeuvres.json").read_text())
    args.out.mkdir(parents=True, exist_ok=True)
    for m in spec["manoeuvres"]:
        times, states = run(m)
        write_csv(args.out / f"{m['name']}.csv", times, states)
        print(f"{m['name']}: {len(times)} rows to {args.out / (m['name'] + '.csv')}")


if __name__ == "__main__":
    main()
