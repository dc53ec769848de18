"""The hydraulic arm of MODEL_SPEC.md §1.3 written independently in Python
(not translated from the Rust code), integrated with scipy's solve_ivp at
rtol 1e-10: the reference solution for the plant FMU's accuracy tests.

The muscles' friction (docs/muscle-hysteresis.md, written from that page
only): with `hysteresis` true the state gets a fifth entry, the friction
force F_h of all six muscles together (a Dahl element),

    dF_h/dt = (n F_c(p_m) v - |v| F_h) / delta_h,   v = R cos(theta) omega
    F_c(p)  = F_h0 + a_h max(p, 0),                 n = N muscles in parallel

starting at 0, and the torque loses F_h R cos(theta). Without it (false,
0 or absent) the state keeps its four entries and every operation is the
one it was before."""
import math

import numpy as np
from scipy.integrate import solve_ivp

DEG = math.pi / 180
M_CAL = dict(N=6, l0=0.1778, r0=6.35e-3, alpha0=29.7 * DEG, R=0.034, theta0=-40 * DEG, theta_max=25 * DEG,
             m_load=4.54, m_arm=0.5, L=0.4182, g=9.81, b_v=3.4, tau_c=0.5, w_eps=0.01, k_stop=5e3, c_stop=50.0,
             p_s=7.6e5, p_t=0.0, c_v=7.062e-8, tau_v=1 / (2 * math.pi * 10), q_sat=4.0 / 6e4, beta_e=6e6,
             V_h=30e-6, G_L=0.0, dp_reg=2000.0, p_floor=-0.9e5, theta_start=-10 * DEG)
# The friction parameters (docs/muscle-hysteresis.md), the FMU's defaults; off in both sets.
HYSTERESIS_DEFAULTS = dict(hysteresis=False, F_h0=1.0, a_h=0.15e-4, delta_h=0.5e-3)
M_CAL.update(HYSTERESIS_DEFAULTS)
M_STIFF = dict(M_CAL, beta_e=1e9, b_v=0.5, q_sat=15.1 / 6e4, tau_c=0.0)
# Absolute tolerances of the reference solutions: theta, omega, p_m, x_v (and F_h).
ATOL = [1e-12, 1e-11, 1e-5, 1e-11]
ATOL_F_H = 1e-9


class Arm:
    def __init__(self, p):
        self.p = p
        self.J = p["m_load"] * p["L"] ** 2 + p["m_arm"] * p["L"] ** 2 / 3
        self.Mg = p["g"] * (p["m_load"] * p["L"] + p["m_arm"] * p["L"] / 2)
        self.A0 = p["N"] * math.pi * p["r0"] ** 2
        self.hysteresis = bool(p.get("hysteresis", False))
        if self.hysteresis:
            h = {k: p.get(k, v) for k, v in HYSTERESIS_DEFAULTS.items()}
            self.F_h0, self.a_h, self.delta_h = h["F_h0"], h["a_h"], h["delta_h"]
            assert self.delta_h > 0, "delta_h must be positive"

    def geometry(self, theta):
        p = self.p
        x = p["R"] * (math.sin(theta) - math.sin(p["theta0"]))
        l = p["l0"] - x
        a0 = p["alpha0"]
        vol = self.A0 * (l / math.sin(a0) ** 2 - l ** 3 / (p["l0"] ** 2 * math.tan(a0) ** 2))
        area = self.A0 * (3 * l ** 2 / (p["l0"] ** 2 * math.tan(a0) ** 2) - 1 / math.sin(a0) ** 2)
        return vol, area

    def holding_pressure(self, theta):
        # the muscles' torque p A R cos(theta) balances gravity minus an external load (which lifts)
        load = self.p.get("tau_load", 0.0)
        if load == 0.0:
            return self.Mg / (self.p["R"] * self.geometry(theta)[1])
        return (self.Mg * math.cos(theta) - load) / (self.p["R"] * self.geometry(theta)[1] * math.cos(theta))

    @staticmethod
    def root(dp, delta):
        return dp / (dp * dp + delta * delta) ** 0.25

    def flow(self, xv, pm):
        p = self.p
        q_in = min(p["c_v"] * max(xv, 0.0) * self.root(p["p_s"] - pm, p["dp_reg"]), p["q_sat"]) if xv > 0 else 0.0
        q_out = p["c_v"] * min(xv, 0.0) * self.root(pm - p["p_t"], p["dp_reg"])
        return q_in + q_out + p["G_L"] * ((p["p_s"] - pm) - (pm - p["p_t"]))

    def rhs(self, t, y, u):
        p = self.p
        if self.hysteresis:
            theta, omega, pm, xv, f_h = y
        else:
            theta, omega, pm, xv = y
        vol, area = self.geometry(theta)
        force = max(pm, 0.0) * max(area, 0.0)
        if theta < p["theta0"]:
            stop = -p["k_stop"] * (theta - p["theta0"]) - p["c_stop"] * min(omega, 0.0)
        elif theta > p["theta_max"]:
            stop = -p["k_stop"] * (theta - p["theta_max"]) - p["c_stop"] * max(omega, 0.0)
        else:
            stop = 0.0
        torque = (force * p["R"] * math.cos(theta) - self.Mg * math.cos(theta) - p["b_v"] * omega
                  - p["tau_c"] * math.tanh(omega / p["w_eps"]) + stop + p.get("tau_load", 0.0))
        q_v = self.flow(xv, pm)
        dp = p["beta_e"] / (vol + p["V_h"]) * (q_v - area * p["R"] * math.cos(theta) * omega)
        if pm <= p["p_floor"] and dp < 0:
            dp = 0.0
        u = min(max(u, -10.0), 10.0)
        if self.hysteresis:
            # the Dahl element of all N muscles: it pulls against the contraction speed v
            v = p["R"] * math.cos(theta) * omega
            torque -= f_h * p["R"] * math.cos(theta)
            level = p["N"] * self.friction_level(pm)
            return [omega, torque / self.J, dp, (u - xv) / p["tau_v"], (level * v - abs(v) * f_h) / self.delta_h]
        return [omega, torque / self.J, dp, (u - xv) / p["tau_v"]]

    def friction_level(self, pm):
        """Coulomb level F_c(p) = F_h0 + a_h max(p, 0) of one muscle at gauge pressure pm."""
        return self.F_h0 + self.a_h * max(pm, 0.0)

    def atol(self):
        return ATOL + [ATOL_F_H] if self.hysteresis else ATOL

    def start(self):
        th = self.p["theta_start"]
        # at rest, with no friction stored (the friction state starts at 0)
        return [th, 0.0, self.holding_pressure(th), 0.0] + ([0.0] if self.hysteresis else [])


def reference_run(params, u_of_interval, hold, t_end, method="Radau"):
    """States at the end of every hold interval; u constant in each (with the
    friction on, F_h is the fifth column). `method`: scipy's solve_ivp method."""
    arm = Arm(params)
    y = np.array(arm.start())
    out = [y.copy()]
    n = int(round(t_end / hold))
    for k in range(n):
        sol = solve_ivp(arm.rhs, (k * hold, (k + 1) * hold), y, method=method, rtol=1e-10,
                        atol=arm.atol(), args=(u_of_interval(k * hold),))
        assert sol.success, sol.message
        y = sol.y[:, -1]
        out.append(y.copy())
    return np.array(out)
