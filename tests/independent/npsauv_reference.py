#!/usr/bin/env python3
"""An independent implementation of the NPS AUV II forward model, for the crate's tests.

Written from the model's specification (docs/model.md: Healey & Lienard 1993 in the 12-state form
of MSS classic npsauv.m, with Murray-Smith's bilinear propeller; the 4-digit inverse mass matrix
below is MSS classic's, as data) without reading the crate's code:
plain NumPy, one function for the derivative, fixed-step RK4 with the inputs held over each step
(sampled at the step's start, as a zero-order hold). It exists so that the crate's forward model is
compared with something that is not itself.

    python3 tests/independent/npsauv_reference.py            # rewrite tests/independent/*.csv
    python3 tests/independent/npsauv_reference.py --out DIR  # write them elsewhere (the test does)

The manoeuvres (inputs, settings, duration) are in manoeuvres.json beside this file; each gives a
CSV of the 12 states every 0.1 s from RK4 with h = 0.01 s.
"""
import argparse
import json
import math
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
DEG = math.pi / 180.0
RPM = 2.0 * math.pi / 60.0

# ---- constants (model.md section 2) ----
L = 5.3
RHO = 1000.0
MASS = 5454.54
WEIGHT = 53400.0
XG, YG, ZG = 0.0, 0.0, 0.061
XB, YB, ZB = 0.0, 0.0, 0.0
IX, IY, IZ = 2038.0, 13587.0, 13587.0
IXY, IYZ, IXZ = -13.58, -13.58, -13.58
CD0 = 0.00385

# ---- hydrodynamic coefficients (section 3) ----
C = dict(
    Xpp=7.0e-3, Xqq=-1.5e-2, Xrr=4.0e-3, Xpr=7.5e-4, Xudot=-7.6e-3, Xwq=-2.0e-1, Xvp=-3.0e-3,
    Xvr=2.0e-2, Xqds=2.5e-2, Xqdb2=-1.3e-3, Xrdr=-1.0e-3, Xvv=5.3e-2, Xww=1.7e-1, Xvdr=1.7e-3,
    Xwds=4.6e-2, Xwdb2=0.5e-2, Xdsds=-1.0e-2, Xdrdr=-1.0e-2, Xqdsn=2.0e-3, Xwdsn=3.5e-3,
    Xdsdsn=-1.6e-3,
    Ypdot=1.2e-4, Yrdot=1.2e-3, Ypq=4.0e-3, Yqr=-6.5e-3, Yvdot=-5.5e-2, Yp=3.0e-3, Yr=3.0e-2,
    Yvq=2.4e-2, Ywp=2.3e-1, Ywr=-1.9e-2, Yv=-1.0e-1, Yvw=6.8e-2, Ydr=2.7e-2,
    Zqdot=-6.8e-3, Zpp=1.3e-4, Zpr=6.7e-3, Zrr=-7.4e-3, Zwdot=-2.4e-1, Zq=-1.4e-1, Zvp=-4.8e-2,
    Zvr=4.5e-2, Zw=-3.0e-1, Zvv=-6.8e-2, Zds=-7.3e-2, Zdb2=-1.3e-2, Zqn=-2.9e-3, Zwn=-5.1e-3,
    Zdsn=-1.0e-2,
    Kpdot=-1.0e-3, Krdot=-3.4e-5, Kpq=-6.9e-5, Kqr=1.7e-2, Kvdot=1.2e-4, Kp=-1.1e-2, Kr=-8.4e-4,
    Kvq=-5.1e-3, Kwp=-1.3e-4, Kwr=1.4e-2, Kv=3.1e-3, Kvw=-1.9e-1, Kdb2=0.0, Kpn=-5.7e-4, Kprop=0.0,
    Mqdot=-1.7e-2, Mpp=5.3e-5, Mpr=5.0e-3, Mrr=2.9e-3, Mwdot=-6.8e-3, Muq=-6.8e-2, Mvp=1.2e-3,
    Mvr=1.7e-2, Muw=1.0e-1, Mvv=-2.6e-2, Mds=-4.1e-2, Mdb2=3.5e-3, Mqn=-1.6e-3, Mwn=-2.9e-3,
    Mdsn=-5.2e-3,
    Npdot=-3.4e-5, Nrdot=-3.4e-3, Npq=-2.1e-2, Nqr=2.7e-3, Nvdot=1.2e-3, Np=-8.4e-4, Nr=-1.6e-2,
    Nvq=-1.0e-2, Nwp=-1.7e-2, Nwr=7.4e-3, Nv=-7.4e-3, Nvw=-2.7e-2, Ndr=-1.3e-2, Nprop=0.0,
)

# ---- propulsion (section 4) ----
D_PROP = 0.30
ALPHA1 = 0.019
ALPHA2 = -0.16
ETA_P = 0.7

# ---- limits (section 1) ----
DELTA_MAX = 20.0 * DEG
N_MAX = 1500.0 * RPM

# The MSS classic inverse mass matrix (section 7), 4 significant digits.
MSS_MINV = np.array([
    [1.662e-4, 1.846e-10, 1.303e-7, 3.726e-9, -1.132e-6, 7.320e-10],
    [1.846e-10, 1.052e-4, 3.843e-10, 9.638e-6, -3.340e-9, 2.368e-6],
    [1.303e-7, 3.843e-10, 4.315e-5, 7.757e-9, -2.357e-6, 1.524e-9],
    [3.726e-9, 9.638e-6, 7.757e-9, 2.431e-4, -6.742e-8, -7.740e-7],
    [-1.132e-6, -3.340e-9, -2.357e-6, -6.742e-8, 2.049e-5, -1.324e-8],
    [7.320e-10, 2.368e-6, 1.524e-9, -7.740e-7, -1.324e-8, 4.838e-5],
])


def skew(a):
    return np.array([[0.0, -a[2], a[1]], [a[2], 0.0, -a[0]], [-a[1], a[0], 0.0]])


def mass_matrix(c, rg=(XG, YG, ZG)):
    r3 = RHO * L**3 / 2.0
    rg = np.array(rg)
    ig = np.array([[IX, -IXY, -IXZ], [-IXY, IY, -IYZ], [-IXZ, -IYZ, IZ]])
    m_rb = np.zeros((6, 6))
    m_rb[:3, :3] = MASS * np.eye(3)
    m_rb[:3, 3:] = -MASS * skew(rg)
    m_rb[3:, :3] = MASS * skew(rg)
    m_rb[3:, 3:] = ig
    a = np.zeros((6, 6))
    a[0, 0] = c["Xudot"]
    a[1, 1], a[1, 3], a[1, 5] = c["Yvdot"], c["Ypdot"], c["Yrdot"]
    a[2, 2], a[2, 4] = c["Zwdot"], c["Zqdot"]
    a[3, 1], a[3, 3], a[3, 5] = c["Kvdot"], c["Kpdot"], c["Krdot"]
    a[4, 2], a[4, 4] = c["Mwdot"], c["Mqdot"]
    a[5, 1], a[5, 3], a[5, 5] = c["Nvdot"], c["Npdot"], c["Nrdot"]
    t = np.diag([1.0, 1.0, 1.0, L, L, L])
    return m_rb - r3 * t @ a @ t


def matlab_sign(v):
    return 1.0 if v > 0 else (-1.0 if v < 0 else 0.0)


INPUTS = ["delta_r", "delta_s", "delta_bp", "delta_bs", "n", "B"]


class Model:
    """The derivative f(x, u) of section 6 to 8 for one set of coefficients and options.

    `settings` (SI): the centres of gravity and buoyancy (xG, yG, zG, xB, yB, zB), the current
    (current_speed, current_direction: where the water flows to, from north) and the actuators'
    rate limits and dead zones (<input>_rate_max, <input>_dead_zone), as docs/model.md names them.
    """

    def __init__(self, coefficients=None, propulsion="bilinear", mass="exact", settings=None):
        self.c = dict(C)
        self.c.update(coefficients or {})
        self.propulsion = propulsion
        s = dict(settings or {})
        self.xg, self.yg, self.zg = s.pop("xG", XG), s.pop("yG", YG), s.pop("zG", ZG)
        self.xb, self.yb, self.zb = s.pop("xB", XB), s.pop("yB", YB), s.pop("zB", ZB)
        self.current = (s.pop("current_speed", 0.0), s.pop("current_direction", 0.0))
        self.rate_max = [s.pop(f"{n}_rate_max", 0.0) for n in INPUTS]
        self.dead_zone = [s.pop(f"{n}_dead_zone", 0.0) for n in INPUTS]
        if s:
            raise ValueError(f"settings unknown to this model: {sorted(s)}")
        rg = (self.xg, self.yg, self.zg)
        self.minv = MSS_MINV if mass == "mss" else np.linalg.inv(mass_matrix(self.c, rg))

    def shape(self, cmd, start, h):
        """The applied inputs of one RK4 step of length h for the commands `cmd` (section 1):
        each through its dead zone, its rate limit against `start` (the applied value at the
        step's start; None: no limit, the run's first step) and its amplitude limit."""
        out = []
        for i, c in enumerate(cmd):
            d = self.dead_zone[i]
            if d > 0.0:
                c = 0.0 if abs(c) <= d else c - math.copysign(d, c)
            rate = self.rate_max[i]
            if rate > 0.0 and start is not None:
                c = min(max(c, start[i] - rate * h), start[i] + rate * h)
            out.append(c)
        return self.saturate(out)

    def saturate(self, cmd):
        dr, ds, dbp, dbs, n, b = cmd
        clip = lambda v, lim: min(max(v, -lim), lim)  # noqa: E731
        return (clip(dr, DELTA_MAX), clip(ds, DELTA_MAX), clip(dbp, DELTA_MAX),
                clip(dbs, DELTA_MAX), clip(n, N_MAX), b)

    def derivative(self, x, cmd):
        """dx/dt: the body accelerations at the velocity relative to the water (section 5 of
        docs/remus100.md for the current), plus the turning current's Dnu_c; the kinematics of
        the velocity over the ground."""
        speed, direction = self.current
        if speed == 0.0:
            acc = self.accelerations(x, cmd)
        else:
            psi, r = x[11], x[5]
            uc, vc = speed * math.cos(direction - psi), speed * math.sin(direction - psi)
            xr = np.array(x, dtype=float)
            xr[0] -= uc
            xr[1] -= vc
            acc = self.accelerations(xr, cmd)
            acc[0] += r * vc
            acc[1] -= r * uc
        u, v, w, p, q, r, _, _, _, phi, theta, psi = x
        cph, sph = math.cos(phi), math.sin(phi)
        cth, sth = math.cos(theta), math.sin(theta)
        cps, sps = math.cos(psi), math.sin(psi)
        tth = math.tan(theta)
        dxe = cps * cth * u + (cps * sth * sph - sps * cph) * v + (sps * sph + cps * cph * sth) * w
        dye = sps * cth * u + (cph * cps + sph * sth * sps) * v + (cph * sth * sps - cps * sph) * w
        dze = -sth * u + cth * sph * v + cph * cth * w
        dphi = p + sph * tth * q + cph * tth * r
        dtheta = cph * q - sph * r
        dpsi = sph / cth * q + cph / cth * r
        return np.concatenate([acc, [dxe, dye, dze, dphi, dtheta, dpsi]])

    def accelerations(self, x, cmd):
        c = self.c
        XG, YG, ZG, XB, YB, ZB = self.xg, self.yg, self.zg, self.xb, self.yb, self.zb
        u, v, w, p, q, r, _, _, _, phi, theta, psi = x
        dr, ds, dbp, dbs, n, b = self.saturate(cmd)
        r2, r3, r4, r5 = (RHO * L**k / 2.0 for k in (2, 3, 4, 5))
        mp = MASS / r3
        W, B = WEIGHT, b

        # propeller loading (eps) with the u = 0 rule of section 9
        if abs(u) < 1e-6:
            eta, sign_u = 0.0, 1.0
        else:
            eta, sign_u = 0.012 * n / u, matlab_sign(u)
        ct = 0.008 * L**2 * abs(eta) * eta / 2.0
        ct1 = 0.008 * L**2 / 2.0
        if ct + 1.0 < 0.0:
            raise ValueError(f"propeller loading undefined: C_t + 1 = {ct + 1.0} < 0")
        eps = -1.0 + (matlab_sign(n) / sign_u) * (math.sqrt(ct + 1.0) - 1.0) / (math.sqrt(ct1 + 1.0) - 1.0)
        if self.propulsion == "original":
            x_prop = r2 * u**2 * CD0 * (abs(eta) * eta - 1.0)
        else:
            thrust = RHO * D_PROP**4 * ALPHA1 * abs(n) * n + RHO * D_PROP**3 * ALPHA2 * abs(n) * u
            x_prop = ETA_P * thrust

        # cross-flow drag (section 5)
        cy = cz = cm = cn = 0.0
        if math.sqrt(v * v + w * w) != 0.0:
            dx = L / 10.0
            for i in range(11):
                xi = -L / 2.0 + i * dx
                a = v + xi * r
                bb = w - xi * q
                ui = math.sqrt(a * a + bb * bb)
                if ui == 0.0:
                    continue
                di = 0.3 * a * a + 0.6 * bb * bb
                cy += dx * di * a / ui
                cz += dx * di * bb / ui
                cm += dx * di * (w + xi * q) / ui * xi
                cn += dx * di * a / ui * xi

        # control forces
        tau1 = (r3 * (c["Xrdr"] * u * r * dr + (c["Xqds"] * ds + c["Xqdb2"] * dbp + c["Xqdb2"] * dbs) * u * q)
                + r2 * (c["Xvdr"] * u * v * dr + (c["Xwds"] * ds + c["Xwdb2"] * dbs + c["Xwdb2"] * dbp) * u * w
                        + (c["Xdsds"] * ds**2 + c["Xdrdr"] * dr**2) * u**2)
                + r3 * c["Xqdsn"] * u * q * ds * eps
                + r2 * (c["Xwdsn"] * u * w * ds + c["Xdsdsn"] * u**2 * ds**2) * eps
                + x_prop)
        tau2 = r2 * c["Ydr"] * u**2 * dr
        tau3 = (r2 * u**2 * (c["Zds"] * ds + c["Zdb2"] * dbs + c["Zdb2"] * dbp)
                + r3 * c["Zqn"] * u * q * eps + r2 * (c["Zwn"] * u * w + c["Zdsn"] * u**2 * ds) * eps)
        tau4 = r4 * c["Kpn"] * u * p * eps + r3 * u**3 * c["Kprop"] + r3 * u**2 * (c["Kdb2"] * dbp + c["Kdb2"] * dbs)
        tau5 = (r4 * c["Mqn"] * u * q * eps + r3 * (c["Mwn"] * w * u + c["Mdsn"] * u**2 * ds) * eps
                + r3 * u**2 * (c["Mds"] * ds + c["Mdb2"] * dbp + c["Mdb2"] * dbs))
        tau6 = r3 * u**2 * c["Nprop"] + r3 * u**2 * c["Ndr"] * dr

        cph, sph = math.cos(phi), math.sin(phi)
        cth, sth = math.cos(theta), math.sin(theta)
        m = MASS
        fx = (r3 * ((mp + c["Xvr"]) * v * r + (c["Xwq"] - mp) * w * q + c["Xvp"] * v * p)
              + r4 * ((mp * XG / L + c["Xqq"]) * q**2 + (mp * XG / L + c["Xrr"]) * r**2 - (mp * YG / L) * p * q
                      + (c["Xpr"] - mp * ZG / L) * p * r + c["Xpp"] * p**2)
              + r2 * (c["Xvv"] * v**2 + c["Xww"] * w**2) - (W - B) * sth + tau1)
        fy = (r2 * (c["Yv"] * u * v + c["Yvw"] * v * w)
              + r3 * (c["Yp"] * u * p + c["Yr"] * u * r + c["Yvq"] * v * q + c["Ywp"] * w * p + c["Ywr"] * w * r)
              + r4 * (c["Ypq"] * p * q + c["Yqr"] * q * r) + (W - B) * cth * sph
              - m * (u * r - w * p + XG * p * q - YG * (p**2 + r**2) + ZG * q * r) + tau2 - RHO / 2.0 * cy)
        fz = (r2 * (c["Zw"] * w * u + c["Zvv"] * v**2)
              + r3 * (c["Zq"] * u * q + c["Zvp"] * v * p + c["Zvr"] * v * r)
              + r4 * (c["Zpp"] * p**2 + c["Zpr"] * p * r + c["Zrr"] * r**2) + (W - B) * cth * cph
              - m * (v * p - u * q + XG * p * r + YG * q * r - ZG * (p**2 + q**2)) + tau3 + RHO / 2.0 * cz)
        fk = (r3 * (c["Kv"] * u * v + c["Kvw"] * v * w)
              + r4 * (c["Kp"] * u * p + c["Kr"] * u * r + c["Kvq"] * v * q + c["Kwp"] * w * p + c["Kwr"] * w * r)
              + r5 * (c["Kpq"] * p * q + c["Kqr"] * q * r) + (IY - IZ) * q * r - IXY * p * r
              - (r**2 - q**2) * IYZ + IXZ * p * q - m * (YG * (v * p - u * q) - ZG * (u * r - w * p))
              + (YG * W - YB * B) * cph * cth - (ZG * W - ZB * B) * cth * sph + tau4)
        fm = (r3 * (c["Muw"] * u * w + c["Mvv"] * v**2)
              + r4 * (c["Muq"] * u * q + c["Mvp"] * v * p + c["Mvr"] * v * r)
              + r5 * (c["Mpp"] * p**2 + c["Mpr"] * p * r + c["Mrr"] * r**2)
              - (XG * W - XB * B) * cph * cth - (ZG * W - ZB * B) * sth + (IZ - IX) * p * r + IXY * q * r
              - IYZ * p * q - (p**2 - r**2) * IXZ + m * (XG * (v * p - u * q) - ZG * (w * q - v * r))
              + tau5 - RHO / 2.0 * cm)
        fn = (r3 * (c["Nv"] * u * v + c["Nvw"] * v * w)
              + r4 * (c["Np"] * u * p + c["Nr"] * u * r + c["Nvq"] * v * q + c["Nwp"] * w * p + c["Nwr"] * w * r)
              + r5 * (c["Npq"] * p * q + c["Nqr"] * q * r) + (XG * W - XB * B) * sph * cth
              + (YG * W - YB * B) * sth + (IX - IY) * p * q + (p**2 - q**2) * IXY + IYZ * p * r
              - IXZ * q * r - m * (XG * (u * r - w * p) - YG * (w * q - v * r)) + tau6 - RHO / 2.0 * cn)

        return self.minv @ np.array([fx, fy, fz, fk, fm, fn])


def command_at(rows, t):
    """The input row in force at grid time t (zero-order hold; a row holds from its own time)."""
    current = rows[0]
    for row in rows:
        if row[0] <= t + 1e-9 * max(abs(t), 1.0):
            current = row
    _, dr, ds, dbp, dbs, n_rpm, b = current
    return (dr * DEG, ds * DEG, dbp * DEG, dbs * DEG, n_rpm * RPM, b)


def setting_value(v):
    """A manoeuvre's setting: SI, or a string ending in deg, deg/s or rpm."""
    if isinstance(v, str):
        for suffix, f in (("deg/s", DEG), ("deg", DEG), ("rpm", RPM)):
            if v.endswith(suffix):
                return float(v[: -len(suffix)]) * f
        return float(v)
    return float(v)


def initial_state(spec, model):
    x0 = np.zeros(12)
    u0 = spec["u0"]
    if u0 == "trim":
        n = command_at(spec["inputs"], 0.0)[4]
        if model.propulsion == "original":
            u0 = 0.012 * n
        else:
            u0 = D_PROP * ALPHA1 * n / abs(ALPHA2)
    x0[0] = u0
    return x0


def run(spec, coefficients=None):
    """(times, states) every `interval` s of one manoeuvre of manoeuvres.json."""
    model = Model(coefficients, spec.get("propulsion", "bilinear"), spec.get("mass_matrix", "exact"),
                  {k: setting_value(v) for k, v in spec.get("settings", {}).items()})
    h, interval, stop = 0.01, 0.1, spec["stop"]
    per_row = round(interval / h)
    steps = round(stop / h)
    x = initial_state(spec, model)
    times, states = [0.0], [x.copy()]
    start = None
    for k in range(steps):
        t = k * h
        cmd = model.shape(command_at(spec["inputs"], t), start, h)
        start = cmd
        k1 = model.derivative(x, cmd)
        k2 = model.derivative(x + h / 2 * k1, cmd)
        k3 = model.derivative(x + h / 2 * k2, cmd)
        k4 = model.derivative(x + h * k3, cmd)
        x = x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        if (k + 1) % per_row == 0:
            times.append((k + 1) * h)
            states.append(x.copy())
    return times, states


NAMES = ["u", "v", "w", "p", "q", "r", "x", "y", "z", "phi", "theta", "psi"]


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
