"""Independent Python reference ("oracle") for the Takosoglu (2020) antagonistic
pneumatic-muscle pair, as proposed in MODEL_SPEC.md section 4.5 (common pneumatic
constants from section 6), extended to the calibration elements, the parameter set P-CAL
and valve mode 2 of the plant's documentation page, "Takosoglu 2020: the antagonistic
pneumatic muscle pair" (cited "docs section N" below; written from a copy of it).

This file is written only from those two documents. It does not reuse and does not
mirror any of the project's Rust code. It is meant to be slow but exact: plain scalar
math, a stiff-capable integrator at tight tolerances, and bracketing roots for the
steady states.

The 5-state model (MODEL_SPEC 4.5; unchanged API)
-------------------------------------------------
State vector  y = [phi, omega, p1, p2, s]
    phi    arm angle [rad], positive = muscle 1 side contracts
    omega  dphi/dt [rad/s]
    p1,p2  ABSOLUTE muscle pressures [Pa] (muscle 1 on valve port 2, muscle 2 on port 4)
    s      normalised spool position [-], -1 (0 V) ... 0 (5 V) ... +1 (10 V)
Input  u = valve voltage [V], clipped to 0..10 V.
rhs, steady_state, run, outputs: as before. They also honour g_v and u_db (which add no
state), and refuse a parameter set with a line, a sensor filter or valve = 2.

The full model (docs sections 2-5)
----------------------------------
State vector (the order of the docs' tolerance list, section 2 "Integration"), STATE_NAMES_FULL:
    [phi, omega, p1, p2, s, pL1, pL2, phi1, phim, pR1, pR2]
    pL1, pL2  ABSOLUTE line pressures at valve ports 2 and 4 [Pa]
    phi1, phim  the two sensor-filter stages [rad]
    pR1, pR2  ABSOLUTE regulated pressures (valve = 2) [Pa]
Inputs (u, p1_cmd, p2_cmd): a number (u) or a dict {"u", "p1_cmd", "p2_cmd"}; the commands
in Pa GAUGE.

Where each part comes from:
    P_NOM's new keys          docs section 3 table (g_v, u_db, V_line, tau_f neutral: 1, 0, 0, 0;
                              C_line, b_line 1e-8, 0.3) and section 5 (tau_r, C_reg, p_start)
    P_CAL                     docs section 4 table "The elements of P-CAL" (g_v 4.43, tau_f 82.6 ms,
                              V_line 12.57 ml, C_line 1e-8, b_line 0.3, V_d 5 ml, u_db 0, J, b_v
                              as P-NOM); "everything else is P-NOM"
    conductances              section 2 "Valve": o(x) = clamp(g_v (x - u_db/5 V), 0, 1),
                              C_l = g_v eps_L C_max
    flows_full, rhs_full      section 2 "Valve", "Line", "Angle sensor", "Pressure", "Arm";
                              section 5 (regulators: first-order p_R, mdot(C_reg, b_cr; p_R -> q))
    start_state               section 2 "Start" (valve 1: flow roots at u_start, p_L = p;
                              valve 2: p = p_R = p_L = p_atm + clamp(p_start, 0, p_s), s = 0;
                              phi by bisection to the last bit in (-90 deg, 90 deg); phi_1 = phi_m = phi)
    validate                  section 2 "Validation", for the parameters added here
    simulate, run_full        section 2 "Integration" (inputs held over each communication
                              step); scipy solve_ivp, LSODA, rtol 1e-10, atol 1e-12 rad / 1e-6 Pa
    outputs_full, record      section 2 "Interface" (phi, phi_m, omega, p1, p2 gauge, s, F1, F2,
                              mdot1, mdot2)
A switched-off element (V_line = 0, tau_f = 0, the regulators with valve = 1, the spool with
valve = 2) keeps its states constant and is not handed to the integrator, so with every
element neutral the full model integrates exactly the 5-state system with the same
floating-point operations: it reproduces `run` bit for bit (a self-check).

The muscles' friction (docs/muscle-hysteresis.md, written from that page only)
-------------------------------------------------------------------------------
With `hysteresis` true (false, 0 or absent: off) the full state gets a twelfth entry,
STATE_NAMES_HYST = STATE_NAMES_FULL + ("H",): H = F_h,1 - F_h,2 [N], the difference of the
two muscles' Dahl friction forces, lumped into one element ("Lumping" and "Where it enters
each plant" on that page):
    dH/dt  = ((F_c(p1 - p_atm) + F_c(p2 - p_atm)) v - |v| H) / delta_h,   v = r_a cos(phi) omega
    F_c(p) = F_h0 + a_h max(p, 0)         (p gauge; F_h0 [N], a_h [m^2], delta_h [m])
    J domega/dt = r_a cos(phi) (F1 - F2) - r_a cos(phi) H - b_v omega + tau_load
H starts at 0 when initialization ends (start_state). The ideal forces F1, F2 are unchanged
(the friction is taken off the pair's pull, not off each force). Off, the state keeps its 11
entries and every operation is the one it was before. The 5-state functions (rhs,
steady_state, run) have no friction and refuse it.

Readings chosen where the docs leave something open:
  * valve = 1: the regulator states take no part; the docs' Start does not set them. Here
    p_Ri = p_i (unobservable).
  * Start: the muscle pressures are brentq roots (xtol 1e-12 Pa, rtol 4 eps), shared with
    blocked_port_pressure, rather than a literal bisection: they agree to ~1e-9 Pa. phi is a
    bisection to the last bit. A zero of F1 - F2 at an end of (-90, 90) deg, or F1 - F2 = 0
    throughout (k_el = 0 with p_start = 0), counts as "no sign change" and is refused.
  * p_start: clipped at 0 (Start), refused above p_s (Validation).
  * mdot1, mdot2 with a line are the flows through the line restriction into the muscles;
    mdot_v1, mdot_v2 (extra outputs) are the valve's / regulators' flows into the ports.
  * V_line is taken as printed, 12.57 ml (pi (2 mm)^2 1 m = 12.566 ml).

Units are SI throughout. In the parameter dict, p_s is the GAUGE supply pressure and
p_atm is absolute; the supply port sits at the absolute pressure p_atm + p_s.

Derivation of alpha0 and k_tl (spec section 4.5)
------------------------------------------------
Pneumatic Tondu-Lopez term: F_pn = pi r0^2 (p - p_atm) [a (1 - k eps)^2 - b],
with a = 3/tan^2(alpha0) and b = 1/sin^2(alpha0).

(1) F_pn(eps = 0, 5 bar gauge) = F_max = 775 N.
    a - b = 3 cos^2/sin^2 - 1/sin^2 = (3 (1 - sin^2) - 1)/sin^2 = 2/sin^2(alpha0) - 3,
    so  sin^2(alpha0) = 2 / (3 + F_max / (pi r0^2 p_s))              (closed form).
(2) F_pn(eps_max, 5 bar) = 0  <=>  (1 - k eps_max)^2 = b/a.
    Taking the root with k eps_max < 1 (the force must fall monotonically to 0):
    k = (1 - sqrt(b/a)) / eps_max,  with  b/a = 1/(3 cos^2(alpha0)).

eps_max: Table 1 gives "29.3 % of Lmax", which is 1 - Lmin/Lmax = 1 - 290/410
= 12/41 = 0.292683 rounded. The spec's k = 1.1357 is only reproduced with the exact
ratio 12/41; with eps_max = 0.293 literally one gets k = 1.13447 (rounds to 1.1345).
We therefore use eps_max = 1 - Lmin/Lmax. (At eps = 0.293 the bracket is then
slightly negative and clipped to 0, so "F(29.3 %) = 0" holds in both readings.)

Computed values (double precision, printed by `python oracle_pair.py`):
    alpha0 = 0.5260040448925764 rad = 30.13781177915451 deg   (rounds to 30.14 deg)
    k_tl   = 1.1357147750980883                                (rounds to 1.1357)
    a = 8.900704853773131, b = 3.9669016179243775              (spec: 8.901, 3.967)
"""

from __future__ import annotations

import math

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

# --------------------------------------------------------------------------------------
# Muscle fit (alpha0, k_tl) from the two Table-1 conditions
# --------------------------------------------------------------------------------------
F_MAX_TABLE1 = 775.0          # N, pneumatic force at eps = 0 and 5 bar gauge
L_MIN_TABLE1 = 0.290          # m, fully contracted length (eps_max = 1 - Lmin/Lmax)


def fit_tondu_lopez(r0=0.010, p_s=5e5, F_max=F_MAX_TABLE1, L_max=0.410, L_min=L_MIN_TABLE1):
    """Return (alpha0 [rad], k_tl) from F_pn(0, p_s) = F_max and F_pn(eps_max, p_s) = 0.

    Closed form, see the module docstring. eps_max = 1 - L_min/L_max.
    """
    area = math.pi * r0 * r0
    sin2 = 2.0 / (3.0 + F_max / (area * p_s))
    alpha0 = math.asin(math.sqrt(sin2))
    a = 3.0 / math.tan(alpha0) ** 2
    b = 1.0 / math.sin(alpha0) ** 2
    eps_max = 1.0 - L_min / L_max
    k_tl = (1.0 - math.sqrt(b / a)) / eps_max
    return alpha0, k_tl


_ALPHA0, _K_TL = fit_tondu_lopez()
# _ALPHA0 = 0.5260040448925764 rad (30.13781 deg), _K_TL = 1.1357147750980883 (see __main__)

# --------------------------------------------------------------------------------------
# Nominal parameter set P-NOM (spec section 4.5 and section 6)
# --------------------------------------------------------------------------------------
P_NOM = {
    # muscle (PAM-20-330, Tondu-Lopez referenced to L_max)
    "r0": 0.010,             # m, internal radius (Dn = 20 mm)
    "alpha0": _ALPHA0,       # rad, braid angle (computed, ~30.14 deg)
    "k_tl": _K_TL,           # -, Tondu-Lopez contraction factor (computed, ~1.1357)
    "L_max": 0.410,          # m, fully extended length (reference of eps)
    "L_n": 0.330,            # m, nominal length (pre-tension spring starts here)
    "k_el": 1000.0,          # N/m, pre-tension spring rate
    "V_d": 20e-6,            # m^3, dead volume (tubing)
    # arm
    "l_c": 0.35,             # m, muscle length at phi = 0
    "r_a": 0.10,             # m, attachment radius on the arm
    "J": 0.05,               # kg m^2
    "b_v": 0.5,              # N m s/rad
    # air supply
    "p_s": 5e5,              # Pa GAUGE supply pressure
    "p_atm": 1.013e5,        # Pa absolute atmosphere / exhaust
    # valve MPYE-5-1/8-HF
    "C_max": 2.72e-8,        # m^3/(s Pa), ISO 6358 sonic conductance at full opening
    "b_cr": 0.32,            # -, critical pressure ratio
    "eps_leak": 0.015,       # -, leakage conductance as a fraction of C_max
    "tau_v": 1.0 / (2.0 * math.pi * 100.0),  # s, spool time constant (100 Hz)
    # gas
    "chi": 1.26,             # polytropic exponent
    "R_air": 287.0,          # J/(kg K)
    "T_air": 293.15,         # K
    # start
    "u_start": 5.0,          # V
    # calibration elements (docs section 2, 4), all NEUTRAL in P-NOM (docs section 3 table)
    "g_v": 1.0,              # -, valve null flow gain (edge opening g_v C_max per unit spool travel)
    "u_db": 0.0,             # V, valve dead band (in volts of u; enters the opening as u_db/5 V)
    "V_line": 0.0,           # m^3, line volume at each valve port; 0 = no line
    "C_line": 1e-8,          # m^3/(s Pa), sonic conductance line -> muscle (unused while V_line = 0)
    "b_line": 0.3,           # -, critical pressure ratio of the line restriction (unused while V_line = 0)
    "tau_f": 0.0,            # s, time constant of each of the two sensor-filter stages; 0 = no filter
    # valve mode and the two pressure regulators (docs section 5)
    "valve": 1,              # 1 = one MPYE 5/3 valve, 2 = two pressure regulators
    "tau_r": 0.020,          # s, first-order pressure response of each regulator
    "C_reg": 2.72e-8,        # m^3/(s Pa), regulator restriction (the MPYE's C_max)
    "p_start": 2.5e5,        # Pa GAUGE, pressure the pair rests at in valve mode 2
    # the muscles' friction (docs/muscle-hysteresis.md; the FMU's defaults), off
    "hysteresis": False,     # the Dahl element of the pair on (True) or the ideal muscles
    "F_h0": 2.0,             # N, Coulomb level of one muscle at zero gauge pressure
    "a_h": 0.3e-4,           # m^2, growth of one muscle's level with its gauge pressure
    "delta_h": 1e-3,         # m, presliding travel
}

# --------------------------------------------------------------------------------------
# Calibrated parameter set P-CAL (docs section 4 table "The elements of P-CAL";
# "Everything else is P-NOM")
# --------------------------------------------------------------------------------------
P_CAL = dict(P_NOM)
P_CAL.update({
    "g_v": 4.43,             # [CAL] valve null flow gain
    "tau_f": 82.6e-3,        # [CAL] two sensor-filter stages of 82.6 ms
    "V_line": 12.57e-6,      # [ASSUMED] 1 m of 4 mm (inner) tube, as the table prints it (12.57 ml)
    "C_line": 1e-8,          # [ASSUMED] about 1 L/(s bar)
    "b_line": 0.3,           # [ASSUMED]
    "V_d": 5e-6,             # [ASSUMED] fittings at the muscle
    "u_db": 0.0,             # [ASSUMED] no dead band
    "J": 0.05,               # as P-NOM
    "b_v": 0.5,              # as P-NOM
})

# ISO 6358 / ISO 8778 reference ("ANR") conditions and the laminar limit of Psi
RHO0 = 1.185                 # kg/m^3
T0 = 293.15                  # K
R_LAM = 0.999                # pressure ratio where Psi switches to the linear branch

# Order of the state vector
STATE_NAMES = ("phi", "omega", "p1", "p2", "s")


def params_with(base=None, **overrides):
    """Copy of `base` (default P_NOM) with keyword overrides. Unknown keys are an error."""
    p = dict(P_NOM if base is None else base)
    for k, v in overrides.items():
        if k not in p:
            raise KeyError(f"unknown parameter {k!r}")
        p[k] = v
    return p


def copy_params(base=None, overrides=None):
    """Same as params_with, with the overrides given as a dict."""
    return params_with(base, **(overrides or {}))


# --------------------------------------------------------------------------------------
# Muscle: force and volume
# --------------------------------------------------------------------------------------
def _ab(params):
    al = params["alpha0"]
    return 3.0 / math.tan(al) ** 2, 1.0 / math.sin(al) ** 2


def pneumatic_force(params, l, p_abs):
    """Pneumatic Tondu-Lopez term only (no pre-tension spring), clipped at 0 [N].

    eps = (L_max - l)/L_max ; F = max(0, pi r0^2 (p - p_atm) [a (1 - k eps)^2 - b]).
    """
    a, b = _ab(params)
    eps = (params["L_max"] - l) / params["L_max"]
    area = math.pi * params["r0"] ** 2
    f = area * (p_abs - params["p_atm"]) * (a * (1.0 - params["k_tl"] * eps) ** 2 - b)
    return max(0.0, f)


def spring_force(params, l):
    """Pre-tension spring: k_el * max(0, l - L_n) [N]."""
    return params["k_el"] * max(0.0, l - params["L_n"])


def force(params, l, p_abs):
    """Total muscle pulling force [N] at length l [m] and ABSOLUTE pressure p_abs [Pa]."""
    return pneumatic_force(params, l, p_abs) + spring_force(params, l)


def force_at_eps(params, eps, p_gauge):
    """Pneumatic force at contraction eps and GAUGE pressure (convenience for checks)."""
    l = params["L_max"] * (1.0 - eps)
    return pneumatic_force(params, l, params["p_atm"] + p_gauge)


def volume(params, l):
    """Muscle volume [m^3]: pi r0^2 L_max (lam b - lam^3 a/3) + V_d, lam = l/L_max."""
    a, b = _ab(params)
    lam = l / params["L_max"]
    return math.pi * params["r0"] ** 2 * params["L_max"] * (lam * b - lam ** 3 * a / 3.0) + params["V_d"]


def dvolume_dl(params, l):
    """dV/dl [m^2] = pi r0^2 (b - lam^2 a)  (chain rule of `volume`)."""
    a, b = _ab(params)
    lam = l / params["L_max"]
    return math.pi * params["r0"] ** 2 * (b - lam * lam * a)


def lengths(params, phi):
    """(l1, l2) [m] for arm angle phi: l1 = l_c - r_a sin(phi), l2 = l_c + r_a sin(phi)."""
    d = params["r_a"] * math.sin(phi)
    return params["l_c"] - d, params["l_c"] + d


# --------------------------------------------------------------------------------------
# Valve: ISO 6358 flow and the MPYE 5/3 edges
# --------------------------------------------------------------------------------------
def psi(r, b_cr):
    """ISO 6358 flow function of the pressure ratio r = p_dn/p_up (0 <= r <= 1).

    1 (choked, r <= b), elliptic sqrt(1 - ((r - b)/(1 - b))^2) up to r = 0.999,
    then a straight line from its value at 0.999 down to 0 at r = 1.
    """
    if r <= b_cr:
        return 1.0
    if r <= R_LAM:
        x = (r - b_cr) / (1.0 - b_cr)
        return math.sqrt(max(0.0, 1.0 - x * x))
    if r >= 1.0:
        return 0.0
    x = (R_LAM - b_cr) / (1.0 - b_cr)
    psi_lam = math.sqrt(max(0.0, 1.0 - x * x))
    return psi_lam * (1.0 - r) / (1.0 - R_LAM)


def mass_flow(C, b_cr, p_up, p_dn, T):
    """Mass flow [kg/s] through conductance C [m^3/(s Pa)] from p_up to p_dn (absolute Pa).

    mdot = C rho0 p_up sqrt(T0/T) Psi(p_dn/p_up, b). If p_dn > p_up the flow reverses:
    the same formula with up/down swapped, with a negative sign.
    """
    if p_dn > p_up:
        return -mass_flow(C, b_cr, p_dn, p_up, T)
    if p_up <= 0.0:
        return 0.0
    return C * RHO0 * p_up * math.sqrt(T0 / T) * psi(p_dn / p_up, b_cr)


def spool_command(u):
    """Normalised spool command s_cmd = (clamp(u, 0, 10) - 5)/5."""
    uc = min(10.0, max(0.0, u))
    return (uc - 5.0) / 5.0


def _o(x):
    return min(1.0, max(0.0, x))


def conductances(params, s):
    """Edge conductances (C_1to2, C_2to3, C_1to4, C_4to5) for spool position s.

    Takosoglu's wiring: s < 0 (u < 5 V) opens 1->2 and 4->5; s > 0 opens 1->4 and 2->3.
    Opening o(x) = clamp(g_v (x - u_db/5 V), 0, 1) (docs section 2 "Valve"); each edge
    carries the leakage C_l = g_v eps_leak C_max on top of its opening. With g_v = 1 and
    u_db = 0 (P-NOM, or a dict without these keys) this is clamp(+-s, 0, 1) and
    eps_leak C_max, bit for bit.
    """
    cm = params["C_max"]
    g = params.get("g_v", 1.0)
    d = params.get("u_db", 0.0) / 5.0
    cl = g * params["eps_leak"] * cm
    o_neg = _o(g * (-s - d))
    o_pos = _o(g * (s - d))
    return (cm * o_neg + cl, cm * o_pos + cl, cm * o_pos + cl, cm * o_neg + cl)


def net_flow_port2(params, s, p1):
    """Net mass flow [kg/s] into the volume on port 2 (muscle 1) at absolute p1."""
    c12, c23, _, _ = conductances(params, s)
    ps_abs = params["p_atm"] + params["p_s"]
    T = params["T_air"]
    b = params["b_cr"]
    return mass_flow(c12, b, ps_abs, p1, T) - mass_flow(c23, b, p1, params["p_atm"], T)


def net_flow_port4(params, s, p2):
    """Net mass flow [kg/s] into the volume on port 4 (muscle 2) at absolute p2."""
    _, _, c14, c45 = conductances(params, s)
    ps_abs = params["p_atm"] + params["p_s"]
    T = params["T_air"]
    b = params["b_cr"]
    return mass_flow(c14, b, ps_abs, p2, T) - mass_flow(c45, b, p2, params["p_atm"], T)


def net_flows(params, s, p1, p2):
    """(mdot_1, mdot_2) [kg/s], net flows into muscle 1 (port 2) and muscle 2 (port 4)."""
    return net_flow_port2(params, s, p1), net_flow_port4(params, s, p2)


# --------------------------------------------------------------------------------------
# Right-hand side
# --------------------------------------------------------------------------------------
def rhs(t, y, u, params):
    """dy/dt for y = [phi, omega, p1, p2, s] at constant valve voltage u [V]."""
    phi, omega, p1, p2, s = y
    r_a = params["r_a"]
    sphi, cphi = math.sin(phi), math.cos(phi)
    l1 = params["l_c"] - r_a * sphi
    l2 = params["l_c"] + r_a * sphi
    dl1 = -r_a * cphi * omega
    dl2 = +r_a * cphi * omega

    # mechanics
    F1 = force(params, l1, p1)
    F2 = force(params, l2, p2)
    tau = r_a * cphi * (F1 - F2)
    # an external load torque on the arm, positive towards positive phi (0 unless given)
    domega = (tau - params["b_v"] * omega + params.get("tau_load", 0.0)) / params["J"]

    # pneumatics
    V1, V2 = volume(params, l1), volume(params, l2)
    dV1 = dvolume_dl(params, l1) * dl1
    dV2 = dvolume_dl(params, l2) * dl2
    m1, m2 = net_flows(params, s, p1, p2)
    RT = params["R_air"] * params["T_air"]
    chi = params["chi"]
    dp1 = chi / V1 * (RT * m1 - p1 * dV1)
    dp2 = chi / V2 * (RT * m2 - p2 * dV2)

    # spool
    ds = (spool_command(u) - s) / params["tau_v"]
    return [omega, domega, dp1, dp2, ds]


# --------------------------------------------------------------------------------------
# Steady states
# --------------------------------------------------------------------------------------
_XTOL = 1e-12
_RTOL = 4.0 * np.finfo(float).eps


def _port_root(fun, params):
    """Pressure [Pa abs] in (p_atm, p_atm + p_s) where fun(p) = 0 (fun is decreasing)."""
    lo = params["p_atm"]
    hi = params["p_atm"] + params["p_s"]
    return brentq(fun, lo, hi, xtol=_XTOL, rtol=_RTOL, maxiter=500)


def blocked_pressure_abs(params, s, port):
    """ABSOLUTE pressure at which port 2 or 4, blocked, settles for spool position s."""
    if port == 2:
        return _port_root(lambda p: net_flow_port2(params, s, p), params)
    if port == 4:
        return _port_root(lambda p: net_flow_port4(params, s, p), params)
    raise ValueError("port must be 2 or 4")


def blocked_port_pressure(params, u, port):
    """GAUGE pressure [Pa] at which port 2 (or 4), blocked, settles at constant voltage u."""
    return blocked_pressure_abs(params, spool_command(u), port) - params["p_atm"]


def phi_limit(params):
    """Angle [rad] where the shorter muscle reaches L_min = L_max (1 - eps_max) = 0.29 m.

    Beyond it the Tondu-Lopez bracket would rise again (unphysical), so the torque
    balance is searched inside +-phi_limit.
    """
    a, b = _ab(params)
    eps_max = (1.0 - math.sqrt(b / a)) / params["k_tl"]
    l_min = params["L_max"] * (1.0 - eps_max)
    x = (params["l_c"] - l_min) / params["r_a"]
    return math.asin(min(1.0, x))


def balance_angle(params, p1, p2):
    """Angle [rad] where F1 = F2 for fixed absolute pressures (brentq in +-phi_limit)."""
    def g(phi):
        l1, l2 = lengths(params, phi)
        return force(params, l1, p1) - force(params, l2, p2)

    lim = phi_limit(params)
    return brentq(g, -lim, lim, xtol=_XTOL, rtol=_RTOL, maxiter=500)


def _require_five_states(params, what):
    """The 5-state functions (rhs, steady_state, run) know no line, filter, regulators or friction."""
    if has_line(params) or has_filter(params) or valve_mode(params) != 1 or has_hysteresis(params):
        raise ValueError(f"{what}: the 5-state model has no line, sensor filter, regulators or friction "
                         "(V_line > 0, tau_f > 0, valve = 2 or hysteresis); use start_state / simulate / run_full")


def steady_state(params, u=None):
    """Start state y0 = [phi, 0, p1, p2, s] at rest for the constant command u (default u_start).

    s = s_cmd(u); each pressure is the root of its net mass flow (omega = 0, so no volume
    term, independent of phi); phi balances the two muscle forces.
    """
    _require_five_states(params, "steady_state")
    if u is None:
        u = params["u_start"]
    s = spool_command(u)
    p1 = blocked_pressure_abs(params, s, 2)
    p2 = blocked_pressure_abs(params, s, 4)
    phi = balance_angle(params, p1, p2)
    return np.array([phi, 0.0, p1, p2, s])


# --------------------------------------------------------------------------------------
# Simulation
# --------------------------------------------------------------------------------------
def default_atol(params):
    """Per-component absolute tolerances for [phi, omega, p1, p2, s]."""
    return np.array([1e-12, 1e-12, 1e-6, 1e-6, 1e-12])


def run(params, u_of_t, hold, t_end, y0=None, *, method="LSODA", rtol=1e-10, atol=None,
        samples_per_hold=1, return_times=False):
    """Simulate with a sample-and-hold input.

    u_of_t(t) is evaluated at the start t_k = k*hold of every hold interval and kept
    constant over [t_k, t_k + hold). Each interval is integrated separately (the input
    is discontinuous at t_k), with solve_ivp(method) at rtol/atol.
    The default is LSODA: on this plant it is about 10x faster than Radau and the two
    agree to ~1e-9 deg / ~1e-4 Pa at rtol = 1e-10 (checked in test_oracle_pair.py);
    pass method="Radau" for the fully implicit reference.

    Returns the states at every multiple of `hold`, shape (n + 1, 5), row k at t = k*hold
    (row 0 = y0). With samples_per_hold = m > 1 the states are also returned at m - 1
    equally spaced points inside every interval, i.e. at t = j*hold/m (shape (n*m + 1, 5)).
    With return_times=True, returns (t, Y).
    """
    _require_five_states(params, "run")
    if y0 is None:
        y0 = steady_state(params)
    if atol is None:
        atol = default_atol(params)
    n = int(round(t_end / hold))
    if abs(n * hold - t_end) > 1e-9 * max(1.0, t_end):
        raise ValueError("t_end must be a multiple of hold")
    m = int(samples_per_hold)
    y = np.array(y0, dtype=float)
    out = [y.copy()]
    times = [0.0]
    for k in range(n):
        t0 = k * hold
        t1 = (k + 1) * hold
        u = float(u_of_t(t0))
        t_eval = None
        if m > 1:
            t_eval = t0 + hold * np.arange(1, m + 1) / m
            t_eval[-1] = t1
        sol = solve_ivp(lambda t, x: rhs(t, x, u, params), (t0, t1), y, method=method,
                        rtol=rtol, atol=atol, t_eval=t_eval)
        if not sol.success:
            raise RuntimeError(f"integration failed in [{t0}, {t1}]: {sol.message}")
        if m > 1:
            for j in range(m):
                out.append(sol.y[:, j].copy())
                times.append(t0 + hold * (j + 1) / m)
        else:
            out.append(sol.y[:, -1].copy())
            times.append(t1)
        y = sol.y[:, -1].copy()
    Y = np.array(out)
    if return_times:
        return np.array(times), Y
    return Y


def outputs(params, y):
    """FMU-style outputs for one state y: angles in rad, pressures in Pa GAUGE, forces in N,
    net mass flows in kg/s."""
    phi, omega, p1, p2, s = (float(v) for v in y)
    l1, l2 = lengths(params, phi)
    m1, m2 = net_flows(params, s, p1, p2)
    return {
        "phi": phi,
        "omega": omega,
        "p1": p1 - params["p_atm"],
        "p2": p2 - params["p_atm"],
        "s": s,
        "F1": force(params, l1, p1),
        "F2": force(params, l2, p2),
        "mdot1": m1,
        "mdot2": m2,
    }


# ======================================================================================
# The full plant: calibration elements and valve mode 2
# (docs /tmp/takosoglu2020-docs.md sections 2, 4, 5; see the module docstring)
# ======================================================================================
STATE_NAMES_FULL = ("phi", "omega", "p1", "p2", "s", "pL1", "pL2", "phi1", "phim", "pR1", "pR2")
IDX = {name: i for i, name in enumerate(STATE_NAMES_FULL)}
# with the friction on (docs/muscle-hysteresis.md): H, the pair's Dahl state, appended
STATE_NAMES_HYST = STATE_NAMES_FULL + ("H",)
IDX_H = len(STATE_NAMES_FULL)
OUTPUT_NAMES = ("phi", "phi_m", "omega", "p1", "p2", "s", "F1", "F2", "mdot1", "mdot2")


def valve_mode(params):
    """1 = one MPYE 5/3 valve, 2 = two pressure regulators (parameter `valve`, default 1)."""
    return int(params.get("valve", 1))


def has_line(params):
    """True if the pneumatic line element is on (V_line > 0)."""
    return params.get("V_line", 0.0) > 0.0


def has_filter(params):
    """True if the two-stage angle-sensor filter is on (tau_f > 0)."""
    return params.get("tau_f", 0.0) > 0.0


def has_hysteresis(params):
    """True if the muscles' friction is on (parameter `hysteresis`; false, 0 or absent: off)."""
    return bool(params.get("hysteresis", False))


def n_states(params):
    """Length of the full state: 11 (STATE_NAMES_FULL), 12 with the friction (STATE_NAMES_HYST)."""
    return len(STATE_NAMES_HYST) if has_hysteresis(params) else len(STATE_NAMES_FULL)


def _friction(params, name):
    return params.get(name, P_NOM[name])


def friction_level(params, p1, p2):
    """Level of the pair's Dahl element [N]: F_c(p1 - p_atm) + F_c(p2 - p_atm) at ABSOLUTE
    p1, p2, with F_c(p) = F_h0 + a_h max(p, 0) (docs/muscle-hysteresis.md)."""
    f0, a = _friction(params, "F_h0"), _friction(params, "a_h")
    pa = params["p_atm"]
    return (f0 + a * max(p1 - pa, 0.0)) + (f0 + a * max(p2 - pa, 0.0))


def active_states(params):
    """Indices (into STATE_NAMES_FULL) of the states that evolve for this parameter set.

    A switched-off element keeps its states constant and takes no part (docs section 2),
    so only these are handed to the integrator: with every element neutral (P-NOM) they
    are exactly [phi, omega, p1, p2, s], the 5-state model. With the friction on, the
    pair's Dahl state IDX_H (STATE_NAMES_HYST) is appended.
    """
    idx = [0, 1, 2, 3]
    if valve_mode(params) == 1:
        idx.append(4)                       # the spool; frozen at 0 with valve = 2
    if has_line(params):
        idx += [5, 6]
    if has_filter(params):
        idx += [7, 8]
    if valve_mode(params) == 2:
        idx += [9, 10]
    if has_hysteresis(params):
        idx.append(IDX_H)
    return idx


def validate(params):
    """The docs' validation (section 2 "Validation") for the parameters this extension adds,
    plus p_s <= 0.5 MPa and a leaking valve. Raises ValueError naming the parameter."""
    def bad(name, why):
        raise ValueError(f"{name} = {params.get(name)!r}: {why}")

    if valve_mode(params) not in (1, 2):
        bad("valve", "must be 1 or 2")
    if params["p_s"] > 5e5:
        bad("p_s", "must be <= 0.5 MPa")
    tf = params.get("tau_f", 0.0)
    if not (tf == 0.0 or tf >= 1e-4):
        bad("tau_f", "must be 0 or >= 0.1 ms")
    vl = params.get("V_line", 0.0)
    if not (vl == 0.0 or vl >= 1e-7):
        bad("V_line", "must be 0 or >= 0.1 ml")
    if not params.get("g_v", 1.0) > 0.0:
        bad("g_v", "must be > 0")
    if not params.get("u_db", 0.0) >= 0.0:
        bad("u_db", "must be >= 0")
    if not params["eps_leak"] > 0.0:
        bad("eps_leak", "must be > 0 (the start needs every edge to leak)")
    if has_line(params):
        if not params["C_line"] > 0.0:
            bad("C_line", "must be > 0")
        if not 0.0 <= params["b_line"] < 1.0:
            bad("b_line", "must be in [0, 1)")
    if params.get("p_start", 0.0) > params["p_s"]:
        bad("p_start", "must be <= p_s")
    if valve_mode(params) == 2:
        if not params["tau_r"] > 0.0:
            bad("tau_r", "must be > 0")
        if not params["C_reg"] > 0.0:
            bad("C_reg", "must be > 0")
    if has_hysteresis(params):
        if not _friction(params, "delta_h") > 0.0:
            bad("delta_h", "must be > 0 with the friction on")
        for name in ("F_h0", "a_h"):
            if not _friction(params, name) >= 0.0:
                bad(name, "must be >= 0")


def _inputs(params, v):
    """Normalise an input value to (u, p1_cmd, p2_cmd).

    v is a number (the valve voltage u), or a dict with any of "u", "p1_cmd", "p2_cmd"
    (commands in Pa GAUGE), or a 3-sequence (u, p1_cmd, p2_cmd). Missing entries default
    to the start command: u = u_start, p1_cmd = p2_cmd = p_start.
    """
    if isinstance(v, dict):
        unknown = set(v) - {"u", "p1_cmd", "p2_cmd"}
        if unknown:
            raise KeyError(f"unknown input(s) {sorted(unknown)}")
        return (float(v.get("u", params["u_start"])),
                float(v.get("p1_cmd", params.get("p_start", 0.0))),
                float(v.get("p2_cmd", params.get("p_start", 0.0))))
    if np.ndim(v) == 0:
        return (float(v), float(params.get("p_start", 0.0)), float(params.get("p_start", 0.0)))
    u, c1, c2 = v
    return float(u), float(c1), float(c2)


def regulator_setpoint(params, p_cmd):
    """ABSOLUTE set pressure of a regulator: p_atm + clamp(p_cmd, 0, p_s) (docs section 5)."""
    return params["p_atm"] + min(params["p_s"], max(0.0, p_cmd))


def flows_full(params, y):
    """(mdot_v1, mdot_v2, mdot_1, mdot_2) [kg/s] for a full state y (11 entries).

    mdot_vi: net flow of the valve (valve = 1: the MPYE edges, section 2) or of regulator i
    (valve = 2: mdot(C_reg, b_cr; p_Ri -> q_i), section 5) into port i, evaluated at the
    port pressure q_i = p_Li with a line, else p_i.
    mdot_i: net flow into muscle i, through the line restriction mdot(C_line, b_line;
    p_Li -> p_i) with a line, else mdot_vi (section 2 "Line").
    """
    p1, p2 = y[2], y[3]
    line = has_line(params)
    if line:
        q1, q2 = y[5], y[6]
    else:
        q1, q2 = p1, p2
    if valve_mode(params) == 1:
        mv1, mv2 = net_flows(params, y[4], q1, q2)
    else:
        T = params["T_air"]
        mv1 = mass_flow(params["C_reg"], params["b_cr"], y[9], q1, T)
        mv2 = mass_flow(params["C_reg"], params["b_cr"], y[10], q2, T)
    if line:
        T = params["T_air"]
        m1 = mass_flow(params["C_line"], params["b_line"], q1, p1, T)
        m2 = mass_flow(params["C_line"], params["b_line"], q2, p2, T)
    else:
        m1, m2 = mv1, mv2
    return mv1, mv2, m1, m2


def rhs_full(t, y, inp, params):
    """dy/dt for the full state y = STATE_NAMES_FULL at held inputs inp = (u, p1_cmd, p2_cmd).

    Switched-off elements get a zero derivative. The arm, muscles and spool are written
    with the very same floating-point operations as `rhs`, so that with every element
    neutral the two agree bit for bit.
    """
    phi, omega, p1, p2, s = y[0], y[1], y[2], y[3], y[4]
    u, c1, c2 = inp
    r_a = params["r_a"]
    sphi, cphi = math.sin(phi), math.cos(phi)
    l1 = params["l_c"] - r_a * sphi
    l2 = params["l_c"] + r_a * sphi
    dl1 = -r_a * cphi * omega
    dl2 = +r_a * cphi * omega

    # mechanics (section 2 "Arm")
    F1 = force(params, l1, p1)
    F2 = force(params, l2, p2)
    tau = r_a * cphi * (F1 - F2)
    # an external load torque on the arm, positive towards positive phi (0 unless given)
    domega = (tau - params["b_v"] * omega + params.get("tau_load", 0.0)) / params["J"]

    # muscles (section 2 "Pressure"), fed by the valve / regulators through the line
    V1, V2 = volume(params, l1), volume(params, l2)
    dV1 = dvolume_dl(params, l1) * dl1
    dV2 = dvolume_dl(params, l2) * dl2
    mv1, mv2, m1, m2 = flows_full(params, y)
    RT = params["R_air"] * params["T_air"]
    chi = params["chi"]
    dp1 = chi / V1 * (RT * m1 - p1 * dV1)
    dp2 = chi / V2 * (RT * m2 - p2 * dV2)

    d = [omega, domega, dp1, dp2, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    if has_hysteresis(params):                                              # muscle-hysteresis.md
        H = y[IDX_H]
        v = r_a * cphi * omega                  # contraction speed of muscle 1
        d[1] = (tau - r_a * cphi * H - params["b_v"] * omega + params.get("tau_load", 0.0)) / params["J"]
        d.append((friction_level(params, p1, p2) * v - abs(v) * H) / _friction(params, "delta_h"))
    if valve_mode(params) == 1:
        d[4] = (spool_command(u) - s) / params["tau_v"]                    # section 2 "Valve"
    else:
        tr = params["tau_r"]                                                # section 5
        d[9] = (regulator_setpoint(params, c1) - y[9]) / tr
        d[10] = (regulator_setpoint(params, c2) - y[10]) / tr
    if has_line(params):                                                   # section 2 "Line"
        k = chi * RT / params["V_line"]
        d[5] = k * (mv1 - m1)
        d[6] = k * (mv2 - m2)
    if has_filter(params):                                                 # section 2 "Angle sensor"
        tf = params["tau_f"]
        d[7] = (phi - y[7]) / tf
        d[8] = (y[7] - y[8]) / tf
    return d


def _bisect_to_last_bit(g, lo, hi, name, value):
    """Root of g in the open interval (lo, hi) by plain bisection until lo and hi are adjacent
    doubles; returns the end with the smaller |g|. g must change sign strictly between the
    ends (g(lo) and g(hi) nonzero and of opposite sign), else ValueError naming `name`: a
    zero at an end is no root inside the open interval, and g = 0 throughout (no force at
    all, e.g. k_el = 0 and p_start = 0) has no unique state of rest."""
    glo, ghi = g(lo), g(hi)
    if glo == 0.0 or ghi == 0.0 or (glo > 0.0) == (ghi > 0.0):
        raise ValueError(f"{name} = {value!r}: no state of rest (no sign change of F1 - F2 "
                         f"in (-90 deg, 90 deg))")
    while True:
        mid = 0.5 * (lo + hi)
        if not (lo < mid < hi):
            break
        gm = g(mid)
        if gm == 0.0:
            return mid
        if (gm > 0.0) == (glo > 0.0):
            lo, glo = mid, gm
        else:
            hi, ghi = mid, gm
    return lo if abs(glo) <= abs(ghi) else hi


def start_state(params, u=None, p_start=None):
    """Full start state (STATE_NAMES_FULL) at rest, as docs section 2 "Start" defines it.

    valve = 1: s = s_cmd(u_start); p_i = root of port i's net valve flow (the blocked-port
      pressure, independent of phi); p_Li = p_i. The regulator states, which take no part,
      are set to p_i as well (the docs do not say; see the module docstring).
    valve = 2: p_i = p_Ri = p_Li = p_atm + clamp(p_start, 0, p_s), s = 0.
    Then phi = root of F1(l1(phi), p1) - F2(l2(phi), p2) in (-90 deg, 90 deg) by bisection to
    the last bit, omega = 0, phi_1 = phi_m = phi. No sign change: ValueError naming u_start
    or p_start. u / p_start override the parameters of the same name.
    """
    validate(params)
    if valve_mode(params) == 1:
        name = "u_start"
        value = params["u_start"] if u is None else u
        s = spool_command(value)
        p1 = blocked_pressure_abs(params, s, 2)
        p2 = blocked_pressure_abs(params, s, 4)
        pr1, pr2 = p1, p2
    else:
        name = "p_start"
        value = params["p_start"] if p_start is None else p_start
        s = 0.0
        p1 = p2 = pr1 = pr2 = regulator_setpoint(params, value)

    def g(phi):
        l1, l2 = lengths(params, phi)
        return force(params, l1, p1) - force(params, l2, p2)

    phi = _bisect_to_last_bit(g, -0.5 * math.pi, 0.5 * math.pi, name, value)
    if has_hysteresis(params):          # the friction starts at zero: nothing stored
        return np.array([phi, 0.0, p1, p2, s, p1, p2, phi, phi, pr1, pr2, 0.0])
    return np.array([phi, 0.0, p1, p2, s, p1, p2, phi, phi, pr1, pr2])


def default_atol_full(params=None):
    """Absolute tolerances for STATE_NAMES_FULL: 1e-12 rad, rad/s, 1; 1e-6 Pa (and 1e-9 N for
    the friction state H when `params` has it on)."""
    atol = [1e-12, 1e-12, 1e-6, 1e-6, 1e-12, 1e-6, 1e-6, 1e-12, 1e-12, 1e-6, 1e-6]
    if params is not None and has_hysteresis(params):
        atol.append(1e-9)
    return np.array(atol)


def simulate(params, inputs, t_points, y0=None, *, method="LSODA", rtol=1e-10, atol=None,
             merge=True):
    """Integrate the full plant over the communication points t_points (increasing, t_0
    first), with the inputs held over every interval [t_k, t_k+1).

    inputs: a callable t_k -> input value, or a sequence with one input value per interval;
      an input value is a number (u) or a dict {"u", "p1_cmd", "p2_cmd"} (see _inputs).
    y0: full start state (default start_state(params)).
    merge=True integrates runs of consecutive intervals with identical inputs in one
      solve_ivp call, reading the states at the communication points from its dense output
      (the exact solution is the same; it is much faster for long held inputs).
      merge=False restarts solve_ivp in every interval, exactly like `run`.
    Only the active states (active_states) are integrated; the others stay constant.

    Returns (t, Y): t = t_points as an array, Y of shape (len(t), 11), row k at t_k
    (12 columns with the friction on, STATE_NAMES_HYST).
    """
    validate(params)
    t = np.asarray(t_points, dtype=float)
    n = len(t) - 1
    if n < 1 or np.any(np.diff(t) <= 0.0):
        raise ValueError("t_points must be increasing, with at least two points")
    if y0 is None:
        y0 = start_state(params)
    y = np.array(y0, dtype=float)
    ns = n_states(params)
    if y.shape != (ns,):
        raise ValueError(f"y0 must be a full state of {ns} entries "
                         f"({'STATE_NAMES_HYST' if ns == 12 else 'STATE_NAMES_FULL'})")
    if atol is None:
        atol = default_atol_full(params)
    atol = np.broadcast_to(np.asarray(atol, dtype=float), (ns,))
    idx = active_states(params)
    atol_a = atol[idx]
    if callable(inputs):
        inp = [_inputs(params, inputs(t[k])) for k in range(n)]
    else:
        if len(inputs) != n:
            raise ValueError("one input value per interval expected")
        inp = [_inputs(params, v) for v in inputs]

    Y = np.empty((n + 1, ns))
    Y[0] = y
    k = 0
    while k < n:
        j = k + 1                                   # the segment covers intervals k .. j-1
        if merge:
            while j < n and inp[j] == inp[k]:
                j += 1
        base = y.copy()
        held = inp[k]

        def fun(tt, x, base=base, held=held):
            full = base.copy()
            full[idx] = x
            d = rhs_full(tt, full, held, params)
            return [d[i] for i in idx]

        t_eval = None if j == k + 1 else t[k + 1:j + 1]
        sol = solve_ivp(fun, (t[k], t[j]), y[idx], method=method, rtol=rtol, atol=atol_a,
                        t_eval=t_eval)
        if not sol.success:
            raise RuntimeError(f"integration failed in [{t[k]}, {t[j]}]: {sol.message}")
        if t_eval is None:
            Y[j] = base
            Y[j, idx] = sol.y[:, -1]
        else:
            Y[k + 1:j + 1] = base
            Y[k + 1:j + 1, idx] = sol.y.T
        y = Y[j].copy()
        k = j
    return t, Y


def run_full(params, inputs_of_t, hold, t_end, y0=None, **kw):
    """`run` for the full plant: communication points k*hold up to t_end, inputs_of_t(t_k)
    held over each; keyword arguments as `simulate`. Returns (t, Y), Y of shape (n + 1, 11)."""
    n = int(round(t_end / hold))
    if abs(n * hold - t_end) > 1e-9 * max(1.0, t_end):
        raise ValueError("t_end must be a multiple of hold")
    t = np.array([k * hold for k in range(n + 1)])
    return simulate(params, inputs_of_t, t, y0, **kw)


def outputs_full(params, y):
    """The FMU's outputs (docs section 2 "Interface") for one full state y.

    phi, phi_m [rad] (phi_m = phi when tau_f = 0), omega [rad/s], p1, p2 [Pa GAUGE], s [-]
    (0 with valve = 2), F1, F2 [N], mdot1, mdot2 [kg/s] (net flows INTO THE MUSCLES, i.e.
    through the line with one). Extra, not FMU outputs: pL1, pL2, pR1, pR2 [Pa gauge] (the
    line and regulator pressures, constant when the element is off) and mdot_v1, mdot_v2
    (the valve's / regulators' net flows into the ports); with the friction on also H [N],
    the pair's Dahl state (F1, F2 stay the ideal muscle forces).
    """
    y = [float(v) for v in y]
    phi, omega, p1, p2 = y[0], y[1], y[2], y[3]
    l1, l2 = lengths(params, phi)
    mv1, mv2, m1, m2 = flows_full(params, y)
    pa = params["p_atm"]
    return {
        "phi": phi,
        "phi_m": y[8] if has_filter(params) else phi,
        "omega": omega,
        "p1": p1 - pa,
        "p2": p2 - pa,
        "s": y[4] if valve_mode(params) == 1 else 0.0,
        "F1": force(params, l1, p1),
        "F2": force(params, l2, p2),
        "mdot1": m1,
        "mdot2": m2,
        "pL1": y[5] - pa,
        "pL2": y[6] - pa,
        "pR1": y[9] - pa,
        "pR2": y[10] - pa,
        "mdot_v1": mv1,
        "mdot_v2": mv2,
    } | ({"H": y[IDX_H]} if has_hysteresis(params) else {})


def record(params, Y):
    """outputs_full for every row of Y, as a dict of arrays (one entry per output)."""
    rows = [outputs_full(params, y) for y in Y]
    return {k: np.array([r[k] for r in rows]) for k in rows[0]}


if __name__ == "__main__":
    a, b = _ab(P_NOM)
    print(f"alpha0 = {P_NOM['alpha0']!r} rad = {math.degrees(P_NOM['alpha0'])!r} deg")
    print(f"k_tl   = {P_NOM['k_tl']!r}")
    print(f"a = {a!r}, b = {b!r}")
    print(f"k_tl with eps_max = 0.293 literally: {(1 - math.sqrt(b / a)) / 0.293!r}")
    for u in (4.8, 5.0, 5.2):
        print(u, "V: port 2", blocked_port_pressure(P_NOM, u, 2) / 1e5,
              "bar(g), port 4", blocked_port_pressure(P_NOM, u, 4) / 1e5, "bar(g)")
    print("steady state 5 V:", steady_state(P_NOM, 5.0))
    for u in (4.8, 5.0, 5.2):
        print("P-CAL", u, "V: port 2", blocked_port_pressure(P_CAL, u, 2) / 1e5, "bar(g)")
    print("P-CAL start 5 V:", start_state(P_CAL))
    print("P-CAL valve 2 start:", start_state(copy_params(P_CAL, {"valve": 2})))
