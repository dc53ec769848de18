"""Independent Python reference ("oracle") of the Hildebrandt et al. (2005) plant.

A planar two-link arm driven by four pneumatic muscles, one antagonistic pair
per joint, each muscle fed by its own 3/3 proportional valve.  The model is
written from MODEL_SPEC.md sections 5 and 6 and the seed paper only (Eq. 1 to
5 of the paper plus the values proposed in spec section 5.3).  It does not use
any code of the project; its purpose is to be an independent check of the
plant FMU.

Conventions (all SI units, angles in rad):

* State vector y (12 entries)::

      [q1, q2, dq1, dq2, p1, p2, p3, p4, s1, s2, s3, s4]

  q are joint angles measured from the neutral pose, p are ABSOLUTE muscle
  pressures, s are normalised valve spool positions in [-1, 1].
* Muscles 1 and 2 act on joint 1, muscles 3 and 4 on joint 2.  Muscle 1 (3) is
  the "a" muscle of its pair: its contraction grows with q, so it pulls q in
  the positive direction.
* Inputs u1..u4 (normalised valve commands, "V"): +1 fills a muscle from the
  supply, -1 vents it to atmosphere, 0 closes the valve apart from leakage.
* The force law uses the GAUGE pressure (spec 5.3; the seed's absolute
  pressure is equivalent after moving p_atm*A(z) into the membrane term).

The muscles' friction (docs/muscle-hysteresis.md, written from that page
only): with the parameter ``hysteresis`` true (false, 0 or absent: off) the
state gets two more entries, STATE_NAMES_HYST = STATE_NAMES + [H1, H2], one
Dahl element per joint (N), the difference F_h,a - F_h,b of its pair::

      dH_j/dt = ((F_c(p_a) + F_c(p_b)) v_j - |v_j| H_j) / delta_h,   v_j = r dq_j
      F_c(p)  = F_h0 + a_h max(p, 0)          (p gauge)
      tau_j  -= r H_j

starting at 0 (start_state).  The muscle forces F1..F4 stay the ideal ones.
Off, the state keeps its 12 entries and every operation is the one it was
before.

Only numpy/scipy are used.  Scalar helpers (leading underscore) are written
with the math module because the integrator evaluates the right-hand side
very often; the public helpers accept scalars or numpy arrays.
"""

import math

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

G_ACC = 9.81  # m/s^2, gravity acceleration (a constant, not a parameter)

_DEG = math.pi / 180.0

# ---------------------------------------------------------------------------
# Parameters (the key names are a contract with the test-suite)
# ---------------------------------------------------------------------------
DEFAULTS = {
    # rigid body
    "l1": 0.5,            # m, link 1 length
    "l2": 0.4,            # m, link 2 length
    "m1": 2.0,            # kg
    "m2": 1.5,            # kg
    "lc1": 0.25,          # m, joint 1 -> centre of mass of link 1
    "lc2": 0.2,           # m, joint 2 -> centre of mass of link 2
    "I1": 2.0 * 0.5 ** 2 / 12.0,   # kg m^2, about the centre of mass (m1 l1^2/12)
    "I2": 1.5 * 0.4 ** 2 / 12.0,   # kg m^2 (m2 l2^2/12)
    "m_p": 0.5,           # kg, payload point mass at the TCP
    "incl": 0.0,          # rad, plane inclination (0: horizontal, no gravity)
    "q1_neutral": 90.0 * _DEG,     # rad, absolute angle of link 1 at q1 = 0
    "q2_neutral": 90.0 * _DEG,     # rad, link 2 relative to link 1 at q2 = 0
    # joint / drive
    "r": 0.10,            # m, pulley radius
    "l_n": 0.40,          # m, rated (nominal) muscle length
    "z0": 0.10,           # -, mean contraction at q = 0
    "q_max": 15.0 * _DEG,  # rad, end stops at +-q_max
    "k_stop": 1.0e4,      # N m/rad
    "c_stop": 50.0,       # N m s/rad
    "b_j": 0.5,           # N m s/rad, joint viscous damping
    # muscle: virtual piston area A(z) = A0 + A1 z + A2 z^2  [m^2]
    "A0": 3.000e-3,
    "A1": -9.9425e-3,
    "A2": 4.9712e-3,
    # muscle: volume V(z) = c0 + c1 z + c2 z^2 + c3 z^3  [m^3]
    "c0": 1.2566e-4,
    "c1": 1.2000e-3,
    "c2": -1.9885e-3,
    "c3": 6.6283e-4,
    # membrane force F(z) = f1 z + f2 z^2 + f3 z^3 + f4 z^f5  [N]
    "f1": 1980.0,
    "f2": 0.0,
    "f3": 0.0,
    "f4": 0.0,
    "f5": 0.5,
    # pneumatics
    "p_s": 6.0e5,         # Pa GAUGE supply pressure
    "p_atm": 1.013e5,     # Pa
    "C_max": 1.36e-8,     # m^3/(s Pa), sonic conductance at full opening
    "u_ov": 0.05,         # -, spool overlap (dead band)
    "C_l": 0.01 * 1.36e-8,  # m^3/(s Pa), leakage conductance
    "b": 0.32,            # -, critical pressure ratio
    "tau_v": 1.0 / (2.0 * math.pi * 100.0),  # s, spool time constant (100 Hz)
    "chi": 1.26,          # -, polytropic exponent
    "R_air": 287.0,       # J/(kg K)
    "T_air": 293.15,      # K
    # start
    "q1_start": 0.0,      # rad
    "q2_start": 0.0,      # rad
    "p_mean_start": 3.0e5,  # Pa GAUGE, mean pressure of each pair at start
    # the muscles' friction (docs/muscle-hysteresis.md; the FMU's defaults), off
    "hysteresis": False,  # a Dahl element per joint (True) or the ideal muscles
    "F_h0": 2.0,          # N, Coulomb level of one muscle at zero gauge pressure
    "a_h": 0.3e-4,        # m^2, growth of one muscle's level with its gauge pressure
    "delta_h": 1.0e-3,    # m, presliding travel
}

# ISO 6358 reference conditions (ANR) and laminar limit (spec section 6)
RHO0 = 1.185    # kg/m^3
T0 = 293.15     # K
R_LAM = 0.999   # pressure ratio above which Psi is linearised to 0 at r = 1

STATE_NAMES = ["q1", "q2", "dq1", "dq2", "p1", "p2", "p3", "p4",
               "s1", "s2", "s3", "s4"]

# absolute tolerances per state (angles, rates, pressures, spools)
ATOL = np.array([1e-12, 1e-12, 1e-10, 1e-10,
                 1e-6, 1e-6, 1e-6, 1e-6,
                 1e-12, 1e-12, 1e-12, 1e-12])
RTOL = 1e-10

# with the friction on: the two joints' Dahl states (N) appended
STATE_NAMES_HYST = STATE_NAMES + ["H1", "H2"]
ATOL_HYST = np.concatenate([ATOL, [1e-9, 1e-9]])


def has_hysteresis(params):
    """True if the muscles' friction is on (``hysteresis``; false, 0 or absent: off)."""
    return bool(params.get("hysteresis", False))


def _friction(params, name):
    return params.get(name, DEFAULTS[name])


def friction_level(params, p_a, p_b):
    """Level (N) of one joint's Dahl element, F_c(p_a) + F_c(p_b) at the GAUGE
    pressures of its two muscles, F_c(p) = F_h0 + a_h max(p, 0)."""
    f0, a = _friction(params, "F_h0"), _friction(params, "a_h")
    return (f0 + a * max(p_a, 0.0)) + (f0 + a * max(p_b, 0.0))


def make_params(**overrides):
    """A copy of DEFAULTS with some entries replaced (unknown keys are an error)."""
    unknown = set(overrides) - set(DEFAULTS)
    if unknown:
        raise KeyError(f"unknown parameter(s): {sorted(unknown)}")
    p = dict(DEFAULTS)
    p.update(overrides)
    return p


# ---------------------------------------------------------------------------
# Rigid body: two links in a plane, payload at the tip
# ---------------------------------------------------------------------------
# Absolute angles: theta1 = q1_neutral + q1 (link 1 against the x axis),
# theta2 = q2_neutral + q2 (link 2 against link 1).
#
# Kinetic energy (each link: translation of its centre of mass plus rotation
# about it; the payload a point mass at distance l2 on link 2):
#   T = 1/2 dq^T M(q) dq with
#   M11 = I1 + m1 lc1^2 + I2 + m2 (l1^2 + lc2^2 + 2 l1 lc2 cos th2)
#             + m_p (l1^2 + l2^2 + 2 l1 l2 cos th2)
#   M12 = I2 + m2 (lc2^2 + l1 lc2 cos th2) + m_p (l2^2 + l1 l2 cos th2)
#   M22 = I2 + m2 lc2^2 + m_p l2^2
# M depends on q2 only.  With h = (m2 l1 lc2 + m_p l1 l2) sin th2 we have
# dM11/dq2 = -2h, dM12/dq2 = -h, dM22/dq2 = 0.

def _h_coeff(par):
    """(m2 l1 lc2 + m_p l1 l2): amplitude of the cos(theta2) coupling terms."""
    return par["m2"] * par["l1"] * par["lc2"] + par["m_p"] * par["l1"] * par["l2"]


def _mass_entries(par, q2):
    th2 = par["q2_neutral"] + q2
    l1, l2, lc1, lc2 = par["l1"], par["l2"], par["lc1"], par["lc2"]
    m1, m2, mp = par["m1"], par["m2"], par["m_p"]
    k = _h_coeff(par)
    c2 = math.cos(th2)
    m22 = par["I2"] + m2 * lc2 ** 2 + mp * l2 ** 2
    m12 = m22 + k * c2
    m11 = (par["I1"] + m1 * lc1 ** 2 + m22 + (m2 + mp) * l1 ** 2 + 2.0 * k * c2)
    return m11, m12, m22


def mass_matrix(params, q):
    """Mass matrix M(q) (2x2, kg m^2)."""
    m11, m12, m22 = _mass_entries(params, float(q[1]))
    return np.array([[m11, m12], [m12, m22]])


def coriolis_matrix(params, q, dq):
    """Coriolis/centrifugal matrix C(q, dq) from the Christoffel symbols.

    C_ij = sum_k c_ijk dq_k,  c_ijk = 1/2 (dM_ij/dq_k + dM_ik/dq_j - dM_jk/dq_i).
    Only q2 enters M, which leaves (h as above)
        C = [[-h dq2, -h (dq1 + dq2)],
             [ h dq1,  0            ]].
    With this choice dM/dt - 2C is skew-symmetric.
    """
    h = _h_coeff(params) * math.sin(params["q2_neutral"] + float(q[1]))
    dq1, dq2 = float(dq[0]), float(dq[1])
    return np.array([[-h * dq2, -h * (dq1 + dq2)], [h * dq1, 0.0]])


def _coriolis_entries(par, q2, dq1, dq2):
    h = _h_coeff(par) * math.sin(par["q2_neutral"] + q2)
    return -h * (2.0 * dq1 * dq2 + dq2 * dq2), h * dq1 * dq1


def coriolis(params, q, dq):
    """The vector C(q, dq) dq (N m)."""
    c1, c2 = _coriolis_entries(params, float(q[1]), float(dq[0]), float(dq[1]))
    return np.array([c1, c2])


def _g_plane(par):
    """Component of gravity in the plane of motion (points to -y)."""
    return G_ACC * math.sin(par["incl"])


def potential_energy(params, q):
    """Gravitational potential energy (J), zero level at y = 0.

    U = g sin(incl) [ m1 y_c1 + m2 y_c2 + m_p y_tcp ] with
    y_c1 = lc1 sin th1, y_c2 = l1 sin th1 + lc2 sin(th1 + th2),
    y_tcp = l1 sin th1 + l2 sin(th1 + th2).
    """
    par = params
    th1 = par["q1_neutral"] + float(q[0])
    th12 = th1 + par["q2_neutral"] + float(q[1])
    m1, m2, mp = par["m1"], par["m2"], par["m_p"]
    y = (m1 * par["lc1"] * math.sin(th1)
         + m2 * (par["l1"] * math.sin(th1) + par["lc2"] * math.sin(th12))
         + mp * (par["l1"] * math.sin(th1) + par["l2"] * math.sin(th12)))
    return _g_plane(par) * y


def _gravity_entries(par, q1, q2):
    # G = dU/dq (dth/dq = 1)
    th1 = par["q1_neutral"] + q1
    th12 = th1 + par["q2_neutral"] + q2
    g = _g_plane(par)
    a = (par["m1"] * par["lc1"] + (par["m2"] + par["m_p"]) * par["l1"]) * g
    b = (par["m2"] * par["lc2"] + par["m_p"] * par["l2"]) * g
    return a * math.cos(th1) + b * math.cos(th12), b * math.cos(th12)


def gravity(params, q):
    """Gravity torque vector G(q) = dU/dq (N m)."""
    g1, g2 = _gravity_entries(params, float(q[0]), float(q[1]))
    return np.array([g1, g2])


def tcp(params, q):
    """Forward kinematics: (x_tcp, y_tcp) in m.  Works element-wise on arrays."""
    th1 = params["q1_neutral"] + np.asarray(q[0], dtype=float)
    th12 = th1 + params["q2_neutral"] + np.asarray(q[1], dtype=float)
    x = params["l1"] * np.cos(th1) + params["l2"] * np.cos(th12)
    y = params["l1"] * np.sin(th1) + params["l2"] * np.sin(th12)
    return x, y


def _wrap(a):
    """Angle wrapped to [-pi, pi)."""
    return (a + math.pi) % (2.0 * math.pi) - math.pi


def ik(params, x, y, elbow=+1):
    """Inverse kinematics: q = (q1, q2) relative to the neutral pose.

    elbow = +1 chooses theta2 in [0, pi] (the branch of the neutral pose with
    theta2 = +90 deg), elbow = -1 the mirrored branch.  Points out of reach
    raise ValueError.
    """
    l1, l2 = params["l1"], params["l2"]
    c = (x * x + y * y - l1 * l1 - l2 * l2) / (2.0 * l1 * l2)
    if c > 1.0 + 1e-12 or c < -1.0 - 1e-12:
        raise ValueError("TCP position out of reach")
    c = min(1.0, max(-1.0, c))
    th2 = (1.0 if elbow >= 0 else -1.0) * math.acos(c)
    th1 = math.atan2(y, x) - math.atan2(l2 * math.sin(th2), l1 + l2 * math.cos(th2))
    return np.array([_wrap(th1 - params["q1_neutral"]),
                     _wrap(th2 - params["q2_neutral"])])


# ---------------------------------------------------------------------------
# Muscle (seed Eq. 4-5, spec 5.3)
# ---------------------------------------------------------------------------

def _area(par, z):
    return par["A0"] + par["A1"] * z + par["A2"] * z * z


def _darea(par, z):
    return par["A1"] + 2.0 * par["A2"] * z


def _membrane(par, z):
    """Membrane ("spring") force F(z) = f1 z + f2 z^2 + f3 z^3 + f4 z^f5."""
    f = z * (par["f1"] + z * (par["f2"] + z * par["f3"]))
    if par["f4"] != 0.0 and z > 0.0:       # z^f5 := 0 for z <= 0
        f += par["f4"] * z ** par["f5"]
    return f


def _membrane_integral(par, z):
    """integral_0^z F(z') dz' (N, per unit contraction)."""
    e = z * z * (par["f1"] / 2.0 + z * (par["f2"] / 3.0 + z * par["f3"] / 4.0))
    if par["f4"] != 0.0 and z > 0.0:
        e += par["f4"] * z ** (par["f5"] + 1.0) / (par["f5"] + 1.0)
    return e


def _force(par, z, pg):
    """Muscle pulling force (N) at contraction z and gauge pressure pg; only pulls."""
    f = pg * _area(par, z) - _membrane(par, z)
    return f if f > 0.0 else 0.0


def _vol(par, z):
    return par["c0"] + z * (par["c1"] + z * (par["c2"] + z * par["c3"]))


def _dvol(par, z):
    return par["c1"] + z * (2.0 * par["c2"] + 3.0 * z * par["c3"])


def muscle_area(params, z):
    """Virtual piston area A(z) (m^2)."""
    return _area(params, np.asarray(z, dtype=float))


def membrane_force(params, z):
    """Membrane force F(z) (N), scalar or array."""
    return np.vectorize(lambda zz: _membrane(params, zz), otypes=[float])(z)


def muscle_force(params, z, p_gauge):
    """Muscle force F = max(p_g A(z) - F(z), 0) (N); p_gauge in Pa gauge."""
    return np.vectorize(lambda zz, pp: _force(params, zz, pp), otypes=[float])(z, p_gauge)


def volume(params, z):
    """Muscle volume V(z) (m^3)."""
    return _vol(params, np.asarray(z, dtype=float))


def dvolume_dz(params, z):
    """dV/dz (m^3 per unit contraction)."""
    return _dvol(params, np.asarray(z, dtype=float))


def contractions(params, q):
    """Contractions (z1, z2, z3, z4) of the four muscles at joint angles q."""
    k = params["r"] / params["l_n"]
    z0 = params["z0"]
    q1, q2 = float(q[0]), float(q[1])
    return np.array([z0 + k * q1, z0 - k * q1, z0 + k * q2, z0 - k * q2])


def free_contraction(params, p_gauge, z_hi=0.95):
    """Contraction z at which the muscle force is zero: p_g A(z) = F(z).

    Searched on (0, z_hi): the first sign change of p_g A(z) - F(z) on a fine
    grid is refined with brentq.  Returns 0.0 if the force is not positive at
    z = 0 (no contraction possible) and nan if there is no root below z_hi.
    """
    g = lambda z: p_gauge * _area(params, z) - _membrane(params, z)  # noqa: E731
    if g(0.0) <= 0.0:
        return 0.0
    zs = np.linspace(0.0, z_hi, 1901)
    prev = zs[0]
    for z in zs[1:]:
        if g(z) <= 0.0:
            return brentq(g, prev, z, xtol=1e-15, rtol=1e-14)
        prev = z
    return float("nan")


# ---------------------------------------------------------------------------
# Valves (seed Eq. 2-3, spec 5.3) and ISO 6358 flow
# ---------------------------------------------------------------------------

def _psi(par, ratio):
    """ISO 6358 flow function Psi(p_dn/p_up, b) for 0 <= ratio <= 1."""
    b = par["b"]
    if ratio <= b:
        return 1.0
    if ratio <= R_LAM:
        x = (ratio - b) / (1.0 - b)
        return math.sqrt(1.0 - x * x)
    # laminar end: straight line from Psi(R_LAM) to 0 at ratio = 1
    x = (R_LAM - b) / (1.0 - b)
    return math.sqrt(1.0 - x * x) * (1.0 - ratio) / (1.0 - R_LAM)


def _mdot(par, C, p_up, p_dn):
    """Mass flow (kg/s) through conductance C from p_up to p_dn (absolute).

    mdot = C rho0 p_up sqrt(T0/T) Psi(p_dn/p_up, b); a negative result means
    flow from p_dn to p_up (the same law with the ends swapped).
    """
    if C == 0.0:
        return 0.0
    sign = 1.0
    if p_dn > p_up:
        p_up, p_dn, sign = p_dn, p_up, -1.0
    if p_up <= 0.0:
        return 0.0
    return sign * C * RHO0 * p_up * math.sqrt(T0 / par["T_air"]) * _psi(par, p_dn / p_up)


def psi(params, ratio):
    """Public, vectorised ISO 6358 flow function."""
    return np.vectorize(lambda r: _psi(params, r), otypes=[float])(ratio)


def mass_flow(params, C, p_up, p_dn):
    """Public, vectorised ISO 6358 mass flow (kg/s), see _mdot."""
    return np.vectorize(lambda c, a, b: _mdot(params, c, a, b),
                        otypes=[float])(C, p_up, p_dn)


def _opening(x):
    return 0.0 if x <= 0.0 else (1.0 if x >= 1.0 else x)


def _conductances(par, s):
    """(C12, C23) for spool position s: supply->muscle and muscle->atmosphere."""
    cm, uov, cl = par["C_max"], par["u_ov"], par["C_l"]
    c12 = cm * _opening((s - uov) / (1.0 - uov)) + cl
    c23 = cm * _opening((-s - uov) / (1.0 - uov)) + cl
    return c12, c23


def conductances(params, s):
    """Public (C12, C23) of one valve at spool position s."""
    return _conductances(params, float(s))


def _valve_flow(par, s, p):
    c12, c23 = _conductances(par, s)
    p_sup = par["p_atm"] + par["p_s"]
    return _mdot(par, c12, p_sup, p) - _mdot(par, c23, p, par["p_atm"])


def valve_flows(params, s, p_abs):
    """Net mass flows (kg/s) into the four muscles.

    mdot_i = mdot(C12(s_i), p_supply -> p_i) - mdot(C23(s_i), p_i -> p_atm).
    s and p_abs are 4-vectors (spool positions, absolute pressures).
    """
    return np.array([_valve_flow(params, float(s[i]), float(p_abs[i])) for i in range(4)])


# ---------------------------------------------------------------------------
# End stops
# ---------------------------------------------------------------------------

def _stop_torque(par, q, dq):
    """Push-only end stop torque at +-q_max.

    Outside the range: -k_stop (q - q_lim), plus damping -c_stop dq only while
    the joint moves further into the stop.  The result never pulls the joint
    into the stop (upper stop: <= 0, lower stop: >= 0).
    """
    qm = par["q_max"]
    if q > qm:
        t = -par["k_stop"] * (q - qm) - (par["c_stop"] * dq if dq > 0.0 else 0.0)
        return min(t, 0.0)
    if q < -qm:
        t = -par["k_stop"] * (q + qm) - (par["c_stop"] * dq if dq < 0.0 else 0.0)
        return max(t, 0.0)
    return 0.0


# ---------------------------------------------------------------------------
# Right-hand side
# ---------------------------------------------------------------------------

def _clamp1(u):
    return -1.0 if u < -1.0 else (1.0 if u > 1.0 else u)


def rhs(t, y, u, tau_ext, params):
    """dy/dt for the 12 states [q1 q2 dq1 dq2 p1..p4 (abs) s1..s4]
    (14 with the friction on: H1, H2 appended).

    u: 4 valve commands (clamped to [-1, 1]); tau_ext: 2 external joint
    torques (N m) that add to the joint torques.
    """
    par = params
    q1, q2, dq1, dq2 = float(y[0]), float(y[1]), float(y[2]), float(y[3])
    p = [float(y[4]), float(y[5]), float(y[6]), float(y[7])]
    s = [float(y[8]), float(y[9]), float(y[10]), float(y[11])]
    r, ln, z0, patm = par["r"], par["l_n"], par["z0"], par["p_atm"]
    k = r / ln

    # contractions and their rates; muscle a of each pair contracts with +q
    z = (z0 + k * q1, z0 - k * q1, z0 + k * q2, z0 - k * q2)
    dz = (k * dq1, -k * dq1, k * dq2, -k * dq2)

    F = [_force(par, z[i], p[i] - patm) for i in range(4)]

    # joint torques: muscles, viscous damping, end stops, external input
    tau1 = (r * (F[0] - F[1]) - par["b_j"] * dq1 + _stop_torque(par, q1, dq1)
            + float(tau_ext[0]))
    tau2 = (r * (F[2] - F[3]) - par["b_j"] * dq2 + _stop_torque(par, q2, dq2)
            + float(tau_ext[1]))
    hyst = has_hysteresis(par)
    if hyst:
        # one Dahl element per joint, driven by muscle a's contraction speed r dq
        H1, H2 = float(y[12]), float(y[13])
        tau1 -= r * H1
        tau2 -= r * H2
        dh = _friction(par, "delta_h")
        v1, v2 = r * dq1, r * dq2
        dH1 = (friction_level(par, p[0] - patm, p[1] - patm) * v1 - abs(v1) * H1) / dh
        dH2 = (friction_level(par, p[2] - patm, p[3] - patm) * v2 - abs(v2) * H2) / dh

    # M(q) q'' = tau - C(q, q') q' - G(q), solved in closed form (2x2)
    m11, m12, m22 = _mass_entries(par, q2)
    c1, c2 = _coriolis_entries(par, q2, dq1, dq2)
    g1, g2 = _gravity_entries(par, q1, q2)
    b1 = tau1 - c1 - g1
    b2 = tau2 - c2 - g2
    det = m11 * m22 - m12 * m12
    ddq1 = (m22 * b1 - m12 * b2) / det
    ddq2 = (m11 * b2 - m12 * b1) / det

    # pressures, seed Eq. 1: dp/dt = chi/V (R T mdot - p dV/dt)
    chi, RT = par["chi"], par["R_air"] * par["T_air"]
    dp = [0.0] * 4
    for i in range(4):
        V = _vol(par, z[i])
        dVdt = _dvol(par, z[i]) * dz[i]
        mdot = _valve_flow(par, s[i], p[i])
        dp[i] = chi / V * (RT * mdot - p[i] * dVdt)

    # spools: first order lag towards the clamped command
    tv = par["tau_v"]
    ds = [(_clamp1(float(u[i])) - s[i]) / tv for i in range(4)]

    if hyst:
        return np.array([dq1, dq2, ddq1, ddq2, dp[0], dp[1], dp[2], dp[3],
                         ds[0], ds[1], ds[2], ds[3], dH1, dH2])
    return np.array([dq1, dq2, ddq1, ddq2, dp[0], dp[1], dp[2], dp[3],
                     ds[0], ds[1], ds[2], ds[3]])


# ---------------------------------------------------------------------------
# Start state
# ---------------------------------------------------------------------------

def pair_pressures(params, q_j, tau_j, p_mean):
    """Gauge pressures (p_a, p_b) of one pair giving the torque tau_j at q_j
    with mean pressure p_mean (closed form, force affine in p):

        p_a A(z_a) - F(z_a) - (p_b A(z_b) - F(z_b)) = tau_j / r
        p_a + p_b = 2 p_mean
    =>  p_a = [tau_j/r + F(z_a) - F(z_b) + 2 p_mean A(z_b)] / (A(z_a) + A(z_b))

    (F(z) here is the membrane force; the pull-only clamp is not considered.)
    """
    k = params["r"] / params["l_n"]
    za = params["z0"] + k * q_j
    zb = params["z0"] - k * q_j
    Aa, Ab = _area(params, za), _area(params, zb)
    pa = ((tau_j / params["r"] + _membrane(params, za) - _membrane(params, zb)
           + 2.0 * p_mean * Ab) / (Aa + Ab))
    return pa, 2.0 * p_mean - pa


def start_state(params):
    """Initial state: at rest at (q1_start, q2_start), spools at 0, each pair's
    pressures holding the gravity torque G_j(q_start) with mean p_mean_start
    (and, with the friction on, H1 = H2 = 0: no friction stored)."""
    q = (params["q1_start"], params["q2_start"])
    G = gravity(params, q)
    pm = params["p_mean_start"]
    p1, p2 = pair_pressures(params, q[0], G[0], pm)
    p3, p4 = pair_pressures(params, q[1], G[1], pm)
    pa = params["p_atm"]
    y = [q[0], q[1], 0.0, 0.0, p1 + pa, p2 + pa, p3 + pa, p4 + pa, 0.0, 0.0, 0.0, 0.0]
    if has_hysteresis(params):
        y += [0.0, 0.0]
    return np.array(y)


# ---------------------------------------------------------------------------
# Simulation with sample-and-hold inputs
# ---------------------------------------------------------------------------

def run(params, u_of_t, hold, t_end, tau_ext=(0.0, 0.0), y0=None,
        method="LSODA", rtol=RTOL, atol=None):
    """Simulate with zero-order-hold inputs.

    u_of_t(t) -> 4 valve commands, evaluated at the start of each hold
    interval and kept constant within it.  tau_ext is a constant pair or a
    callable t -> pair (also held).  Each interval is integrated separately.
    Returns (t, Y): t the n+1 sample times k*hold, Y the (n+1, 12) states
    ((n+1, 14) with the friction on; atol None: ATOL or ATOL_HYST).
    """
    n = int(round(t_end / hold))
    if abs(n * hold - t_end) > 1e-9 * max(1.0, abs(t_end)):
        raise ValueError("t_end must be a multiple of hold")
    y = start_state(params) if y0 is None else np.array(y0, dtype=float)
    if atol is None:
        atol = ATOL_HYST if has_hysteresis(params) else ATOL
    ts = np.arange(n + 1) * hold
    Y = np.empty((n + 1, len(y)))
    Y[0] = y
    for k in range(n):
        t0, t1 = ts[k], ts[k + 1]
        u = np.array(u_of_t(t0), dtype=float).reshape(4)
        te = np.array(tau_ext(t0) if callable(tau_ext) else tau_ext, dtype=float).reshape(2)
        sol = solve_ivp(rhs, (t0, t1), y, method=method, rtol=rtol, atol=atol,
                        args=(u, te, params))
        if not sol.success:
            raise RuntimeError(f"integration failed in [{t0}, {t1}]: {sol.message}")
        y = sol.y[:, -1]
        Y[k + 1] = y
    return ts, Y


# ---------------------------------------------------------------------------
# Outputs and energy
# ---------------------------------------------------------------------------

def outputs(params, y):
    """Output dict for one state (1-D) or many states ((N, 12) array):
    q1, q2, dq1, dq2, p1..p4 (GAUGE, Pa), F1..F4 (N), x_tcp, y_tcp (m);
    for states with the friction ((N, 14)) also H1, H2 (N)."""
    Y = np.atleast_2d(np.asarray(y, dtype=float))
    k = params["r"] / params["l_n"]
    z0, pa = params["z0"], params["p_atm"]
    z = np.stack([z0 + k * Y[:, 0], z0 - k * Y[:, 0], z0 + k * Y[:, 1], z0 - k * Y[:, 1]], axis=1)
    out = {name: Y[:, i] for i, name in enumerate(["q1", "q2", "dq1", "dq2"])}
    for i in range(4):
        out[f"p{i + 1}"] = Y[:, 4 + i] - pa
    for i in range(4):
        out[f"F{i + 1}"] = muscle_force(params, z[:, i], Y[:, 4 + i] - pa)
    x, yy = tcp(params, (Y[:, 0], Y[:, 1]))
    out["x_tcp"], out["y_tcp"] = x, yy
    if Y.shape[1] == len(STATE_NAMES_HYST):
        out["H1"], out["H2"] = Y[:, 12], Y[:, 13]
    if np.ndim(y) == 1:
        out = {key: float(v[0]) for key, v in out.items()}
    return out


# Energy balance
# --------------
# Gas in one muscle, valves closed (mass constant): p V^chi = const, i.e.
# dp/dt = -chi p/V dV/dt (Eq. 1 with mdot = 0).  Then
#   d/dt [p V / (chi - 1)] = (V dp/dt + p dV/dt) / (chi - 1) = -p dV/dt,
# and with the atmosphere term (the muscle pushes the ambient air away)
#   d/dt [p V / (chi - 1) + p_atm V] = -(p - p_atm) dV/dt = -p_g dV/dt.
# The muscle pulls with F = p_g A(z) - F_m(z) over the length change
# l_n dz (contraction z, pulley: l_n dz_a = r dq, l_n dz_b = -r dq), so the
# power it gives the joint is F l_n dz/dt = r (F_a - F_b) dq/dt summed over
# the pair.  The membrane stores E_m = l_n integral_0^z F_m dz', so
#   d/dt [gas + E_m] = -p_g dV/dt + l_n F_m dz/dt
#                    = -p_g (dV/dz - l_n A) dz/dt - F l_n dz/dt.
# If dV/dz = l_n A(z) (true for the default polynomials up to rounding:
# c1 = l_n A0, 2 c2 = l_n A1, 3 c3 = l_n A2) this is exactly minus the power
# delivered to the joint.  The rigid body (Lagrangian, M, C from Christoffel
# symbols) conserves T + U under tau = muscle torques, so with b_j = 0, no
# gravity (incl = 0, U = 0), inside the stops and while no muscle force is
# clipped at zero (F > 0), T + sum(gas + membrane) is constant.

def energy(params, y, include_gravity=False):
    """Kinetic energy + for each muscle p_abs V/(chi-1) + p_atm V
    + l_n * integral_0^z F_m (J).  include_gravity adds the gravitational
    potential (zero for incl = 0)."""
    y = np.asarray(y, dtype=float)
    q, dq = y[0:2], y[2:4]
    M = mass_matrix(params, q)
    e = 0.5 * float(dq @ M @ dq)
    chi, pa, ln = params["chi"], params["p_atm"], params["l_n"]
    for i, z in enumerate(contractions(params, q)):
        V = _vol(params, z)
        e += y[4 + i] * V / (chi - 1.0) + pa * V + ln * _membrane_integral(params, z)
    if include_gravity:
        e += potential_energy(params, q)
    return e
