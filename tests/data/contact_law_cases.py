#!/usr/bin/env python3
"""Writes contact_law_cases.yaml: cases of the contact law with their expected outcome.

The expected values follow the physics as the comment at the top of
lib/dem/contact_law.cpp states it, computed here independently of the C++ code: exact
rational arithmetic (fractions.Fraction) on the double inputs, square roots and pi to 60
digits (decimal), one rounding to double at the end. Standard library only.

    python3 tests/data/contact_law_cases.py   # rewrites tests/data/contact_law_cases.yaml
"""

import decimal
import os
from fractions import Fraction as Q

decimal.getcontext().prec = 60
PI = Q(decimal.Decimal("3.14159265358979323846264338327950288419716939937510582097494"))


def sqrt(q):
    """Square root of a non-negative rational to 60 digits (exact for perfect squares)."""
    q = Q(q)
    if q == 0:
        return Q(0)
    d = decimal.Decimal(q.numerator) / decimal.Decimal(q.denominator)
    return Q(d.sqrt())


def cross(a, b):
    """z component of a x b for 2D vectors."""
    return a[0] * b[1] - a[1] * b[0]


def z_cross(w, r):
    """(w e_z) x r."""
    return (-w * r[1], w * r[0])


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1]


def sign(v):
    return (v > 0) - (v < 0)


def disc(x, y, R, vx=0.0, vy=0.0, w=0.0, fixed=False):
    # Inputs are doubles: the C++ side reads exactly these values.
    return {"x": float(x), "y": float(y), "vx": float(vx), "vy": float(vy), "w": float(w),
            "R": float(R), "fixed": fixed}


# The elastic normal laws by the name of the key contact.normal_law, as
# lib/dem/contact_law_parts.hpp states them: the force f(k_n, delta, R_i, R_j) and the
# factor of the dashpot, sqrt(stiffness / k_n).
NORMAL_LAWS = {
    "linear": (lambda k_n, delta, R_i, R_j: k_n * delta,
               lambda delta, R_i, R_j: Q(1)),
    "hertz": (lambda k_n, delta, R_i, R_j: k_n * delta * sqrt(abs(delta) / (R_i + R_j)),
              lambda delta, R_i, R_j: sqrt(Q(3, 2) * sqrt(abs(delta) / (R_i + R_j)))),
}


# The tangential spring's stiffness laws by the name of the key contact.tangential_law:
# k_t(k_t, delta, R_i, R_j), the stiffness of f_t = -k_t(delta) xi.
TANGENTIAL_LAWS = {
    "linear": lambda k_t, delta, R_i, R_j: k_t,
    "mindlin": lambda k_t, delta, R_i, R_j: Q(3, 2) * k_t * sqrt(abs(delta) / (R_i + R_j)),
}


def law(k_n, k_t, mu, damping, density=1.0, clip=True, coulomb="total", lever="midpoint",
        spring="rectangle", normal="linear", tangential="linear"):
    out = {"k_n": float(k_n), "k_t": float(k_t), "mu": float(mu),
           "damping": {k: float(v) for k, v in damping.items()}, "density": float(density),
           "clip": clip, "coulomb": coulomb, "lever": lever, "tangential_spring": spring,
           "normal_law": normal}
    if tangential != "linear":  # the key absent: the constant k_t
        out["tangential_law"] = tangential
    return out


def expected(case):
    """The law of contact_law.cpp for one pair i < j: force on j, torques, spring."""
    p, di, dj = case["law"], case["disc_i"], case["disc_j"]
    F = lambda v: Q(v)  # exact value of a double
    k_n, k_t_scale, mu = F(p["k_n"]), F(p["k_t"]), F(p["mu"])
    R_i, R_j = F(di["R"]), F(dj["R"])

    # Separation x_j - x_i + shift, unit normal i -> j, tangent t = e_z x n, overlap.
    r = (F(dj["x"]) - F(di["x"]) + F(case["shift"]), F(dj["y"]) - F(di["y"]))
    d = sqrt(dot(r, r))
    delta = R_i + R_j - d
    trapezoid = p["tangential_spring"] == "trapezoid"
    if delta < 0:  # apart: no force, the history is forgotten
        # (v_t(t) is part of the trapezoid's history; the rectangle law keeps none)
        return {"touching": False, "fx": 0.0, "fy": 0.0, "torque_i": 0.0, "torque_j": 0.0,
                "f_n": 0.0, "f_t": 0.0, "xi": 0.0, "sliding": False,
                "vt_previous": 0.0 if trapezoid else case["vt_previous"]}
    n = (r[0] / d, r[1] / d)
    t = (-n[1], n[0])
    k_t = TANGENTIAL_LAWS[p.get("tangential_law", "linear")](k_t_scale, delta, R_i, R_j)

    # Damping coefficient c of the pair (a fixed disc is infinitely heavy).
    mass = lambda dd: F(p["density"]) * PI * F(dd["R"]) ** 2
    if di["fixed"]:
        m_eff = mass(dj)
    elif dj["fixed"]:
        m_eff = mass(di)
    else:
        m_eff = mass(di) * mass(dj) / (mass(di) + mass(dj))
    damp = p["damping"]
    if "c" in damp:
        c = F(damp["c"])
    elif "zeta" in damp:
        c = 2 * F(damp["zeta"]) * sqrt(k_n * m_eff)
    else:
        c = m_eff * F(damp["gamma_n"])

    # Lever arms: contact point at a_i n from centre i and at -a_j n from centre j.
    a_i = R_i - delta / 2 if p["lever"] == "midpoint" else R_i
    a_j = R_j - delta / 2 if p["lever"] == "midpoint" else R_j
    arm_i = (a_i * n[0], a_i * n[1])
    arm_j = (-a_j * n[0], -a_j * n[1])

    # Velocities of the two material contact points (v + w x arm); j's relative to i's.
    spin_i = z_cross(F(di["w"]), arm_i)
    spin_j = z_cross(F(dj["w"]), arm_j)
    u_i = (F(di["vx"]) + spin_i[0], F(di["vy"]) + spin_i[1])
    u_j = (F(dj["vx"]) + spin_j[0], F(dj["vy"]) + spin_j[1])
    v_rel = (u_j[0] - u_i[0], u_j[1] - u_i[1])
    v_n, v_t = dot(v_rel, n), dot(v_rel, t)

    # Kelvin-Voigt normal force, the total optionally clipped at 0.
    force_law, dashpot_factor = NORMAL_LAWS[p["normal_law"]]
    f_elastic = force_law(k_n, delta, R_i, R_j)
    c_delta = c * dashpot_factor(delta, R_i, R_j)
    f_n = f_elastic - c_delta * v_n
    clipped = p["clip"] and f_n < 0
    if clipped:
        f_n = Q(0)

    # Spring: the signed length along the current tangent, advanced by the integral of v_t
    # over the step: rectangle v_t(t+h) h; trapezoid (v_t(t) + v_t(t+h)) h / 2 with v_t(t)
    # the record's, or v_t(t+h) when the contact is new (the rectangle for that step).
    dt = F(case["dt_inc"])
    if trapezoid:
        vt_start = F(case["vt_previous"]) if case["touching"] else v_t
        xi_adv = F(case["xi"]) + (vt_start + v_t) * dt / 2
        vt_after = v_t
    else:
        xi_adv = F(case["xi"]) + v_t * dt
        vt_after = F(case["vt_previous"])
    f_trial = -k_t * xi_adv
    cap = mu * (abs(f_n) if p["coulomb"] == "total" else f_elastic)
    sliding = abs(f_trial) > cap
    if sliding:  # mu N against the spring, the spring truncated to the cap
        f_t = -sign(xi_adv) * cap
        xi_after = sign(xi_adv) * cap / k_t
    else:
        f_t = f_trial
        xi_after = xi_adv

    def forces(f_t):
        """Force on j (i gets the opposite) and the torques of the force at the contact."""
        force = (f_n * n[0] + f_t * t[0], f_n * n[1] + f_t * t[1])
        return force, cross(arm_i, (-force[0], -force[1])), cross(arm_j, force)

    force, torque_i, torque_j = forces(f_t)

    # Scales of the tolerance: the largest terms whose rounding enters each result.
    speed = max(sqrt(dot(v_rel, v_rel)), abs(F(case["vt_previous"])))
    force_scale = max(f_elastic, c_delta * speed, k_t * (abs(F(case["xi"])) + speed * dt),
                      abs(f_n), abs(f_t), cap)
    spring_scale = max(abs(F(case["xi"])), abs(xi_adv), speed * dt, force_scale / k_n)
    # The static network's frozen regimes: the same f_n with f_t held at the full spring
    # force (sticking) or at +-mu N (sliding), for the cases it covers (at rest, either
    # lever arm).
    at_rest = all(F(dd[k]) == 0 for dd in (di, dj) for k in ("vx", "vy", "w"))
    frozen = {}
    if at_rest:
        for regime, ft in (("stick", f_trial), ("slide_plus", cap), ("slide_minus", -cap)):
            fo, ti, tj = forces(ft)
            frozen[regime] = {"fx": float(fo[0]), "fy": float(fo[1]), "torque_i": float(ti),
                              "torque_j": float(tj), "f_t": float(ft)}
    out = {
        "touching": True,
        "fx": float(force[0]), "fy": float(force[1]),
        "torque_i": float(torque_i), "torque_j": float(torque_j),
        "f_n": float(f_n), "f_t": float(f_t), "xi": float(xi_after), "sliding": sliding,
        "vt_previous": float(vt_after),
        # Intermediate quantities, for implementations that expose them.
        "delta": float(delta), "c": float(c), "v_n": float(v_n), "v_t": float(v_t),
        "clipped": clipped, "xi_advanced": float(xi_adv),
        "f_t_trial": float(f_trial), "f_t_cap": float(cap),
        "scale": {"force": float(force_scale),
                  "torque": float(force_scale * max(R_i, R_j)),
                  "spring": float(spring_scale)},
    }
    if frozen:
        out["frozen"] = frozen
    return out


def case(name, why, law_, i, j, xi=0.0, dt_inc=1e-3, shift=0.0, touching=True, vt_previous=0.0):
    return {"name": name, "why": why, "law": law_, "disc_i": i, "disc_j": j,
            "shift": float(shift), "xi": float(xi), "vt_previous": float(vt_previous),
            "touching": touching, "dt_inc": float(dt_inc)}


PAPER = dict(k_n=1000.0, k_t=500.0, mu=0.5)

CASES = [
    case("head_on_compression_damped",
         "closing along x, a new contact: spring plus dashpot push, no tangential part",
         law(**PAPER, damping={"zeta": 0.7}),
         disc(2.0, 1.0, 0.5, vx=0.6, vy=0.1), disc(2.98, 1.0, 0.5, vx=-0.4, vy=0.1),
         touching=False),
    case("head_on_opening_damped",
         "opening along a 3-4-5 line: the dashpot reduces the push, which stays > 0",
         law(**PAPER, damping={"zeta": 0.7}),
         disc(1.0, 1.0, 0.5), disc(1.0 + 75 / 128, 1.0 + 100 / 128, 0.5, vx=0.03, vy=0.04)),
    case("opening_clipped",
         "dashpot larger than the spring on unloading: total clipped to 0, cap 0, spring reset",
         law(**PAPER, damping={"zeta": 1.0}),
         disc(0.0, 0.0, 0.5, vx=-0.5), disc(1.09, 0.0, 0.6, vx=0.5, vy=0.2), xi=0.05),
    case("opening_unclipped_attracts",
         "the same unloading without clipping: the dashpot pulls, the cap uses |f_n|",
         law(**PAPER, damping={"zeta": 1.0}, clip=False),
         disc(0.0, 0.0, 0.5, vx=-0.5), disc(1.09, 0.0, 0.6, vx=0.5, vy=0.2), xi=0.05),
    case("oblique_stick",
         "oblique contact with sliding velocity below the cap: the spring advances and sticks",
         law(**PAPER, damping={"zeta": 0.5}),
         disc(3.0, 2.0, 0.5, vx=0.1, vy=-0.2), disc(3.55, 2.8, 0.5, vx=-0.3, vy=0.1), xi=-0.002),
    case("slide_cap_on_total",
         "spring beyond the cap while closing: slides at mu (k_n delta - c v_n)",
         law(**PAPER, damping={"zeta": 0.8}),
         disc(0.0, 0.0, 0.5, vx=0.2), disc(0.3, 0.9, 0.5, vx=0.1, vy=-0.3), xi=0.08),
    case("slide_cap_on_elastic",
         "the same state with the cap on k_n delta only",
         law(**PAPER, damping={"zeta": 0.8}, coulomb="elastic"),
         disc(0.0, 0.0, 0.5, vx=0.2), disc(0.3, 0.9, 0.5, vx=0.1, vy=-0.3), xi=0.08),
    case("rotating_midpoint_lever",
         "spins only: v_t = -(a_i w_i + a_j w_j), arms R - delta/2",
         law(**PAPER, damping={"zeta": 0.3}),
         disc(5.0, 5.0, 0.4, w=3.0), disc(5.0 + 0.35, 5.0 + 0.6, 0.3, w=-1.5), xi=0.001,
         dt_inc=2e-3),
    case("rotating_radius_lever",
         "the same spins with arms R (LAMMPS): different v_t and torques",
         law(**PAPER, damping={"zeta": 0.3}, lever="radius"),
         disc(5.0, 5.0, 0.4, w=3.0), disc(5.0 + 0.35, 5.0 + 0.6, 0.3, w=-1.5), xi=0.001,
         dt_inc=2e-3),
    case("periodic_image",
         "i near x = 0, j near x = W = 20: the separation uses j's image (shift = -W)",
         law(**PAPER, damping={"zeta": 0.6}),
         disc(0.25, 3.0, 0.5, vx=0.1, vy=0.05, w=0.4), disc(19.375, 3.25, 0.45, vx=-0.1, w=-0.2),
         shift=-20.0, xi=0.0015),
    case("fixed_disc_below",
         "j rests on a fixed bottom grain i: c from the mobile disc's mass",
         law(**PAPER, damping={"zeta": 1.0}, density=2.0),
         disc(4.0, 0.0, 0.6, fixed=True), disc(4.4, 1.0, 0.5, vx=0.05, vy=-0.1, w=0.7),
         xi=-0.001),
    case("k_t_zero",
         "no tangential spring: no tangential force, the spring still advances",
         law(1000.0, 0.0, 0.5, damping={"zeta": 0.5}),
         disc(0.0, 0.0, 0.5, vy=0.3, w=1.0), disc(0.97, 0.1, 0.5, vy=-0.2), xi=0.002),
    case("mu_zero",
         "frictionless at rest: any spring slides at cap 0 and is truncated to 0",
         law(1000.0, 500.0, 0.0, damping={"zeta": 1.0}),
         disc(0.0, 0.0, 0.5), disc(0.6, 0.78, 0.5), xi=0.01),
    case("static_oblique_stick",
         "at rest on a 5-12-13 line with a spring inside the cap",
         law(**PAPER, damping={"zeta": 1.0}),
         disc(2.0, 2.0, 0.5), disc(2.0 + 5 * 0.0751953125, 2.0 + 12 * 0.0751953125, 0.5),
         xi=0.0035),
    case("static_slide",
         "at rest with a spring beyond the cap: slides at mu k_n delta",
         law(**PAPER, damping={"zeta": 1.0}),
         disc(1.0, 1.0, 0.5), disc(1.7, 1.68, 0.55), xi=-0.1),
    case("static_exactly_at_cap_sticks",
         "dyadic numbers, |k_t xi| = mu k_n delta exactly: the cap is not exceeded, sticks",
         law(1024.0, 512.0, 0.5, damping={"zeta": 1.0}),
         disc(0.0, 0.0, 0.5), disc(0.0, 0.984375, 0.5), xi=-0.015625),
    case("static_on_fixed_disc",
         "mobile i resting on a fixed j at rest, spring beyond the cap",
         law(**PAPER, damping={"zeta": 1.0}),
         disc(7.0, 1.9, 0.5), disc(7.2, 1.0, 0.45, fixed=True), xi=0.04),
    case("static_radius_lever_on_fixed_disc",
         "mobile i at rest on a fixed j with arms R (the LAMMPS law's lever), spring inside the cap",
         law(**PAPER, damping={"zeta": 1.0}, lever="radius"),
         disc(7.0, 1.9, 0.5), disc(7.2, 1.0, 0.45, fixed=True), xi=0.004),
    case("lammps_deck",
         "the LAMMPS law: gamma_n damping, no clipping, arms R, closing with spin",
         law(**PAPER, damping={"gamma_n": 40.0}, clip=False, lever="radius"),
         disc(0.0, 0.0, 0.5, vx=0.3, w=2.0), disc(0.8, 0.55, 0.5, vx=-0.2, vy=-0.1, w=1.0),
         xi=-0.004),
    case("apart_forgets_history",
         "the gap has opened: no force, the spring and sliding flag are reset",
         law(**PAPER, damping={"zeta": 1.0}),
         disc(0.0, 0.0, 0.5, vx=-0.1), disc(1.01, 0.0, 0.5, vx=0.1), xi=0.01),
    case("hertz_head_on_compression_damped",
         "the head-on compression with the Hertz spring: k_n delta sqrt(delta / (R_i + R_j))",
         law(**PAPER, damping={"zeta": 0.7}, normal="hertz"),
         disc(2.0, 1.0, 0.5, vx=0.6, vy=0.1), disc(2.98, 1.0, 0.5, vx=-0.4, vy=0.1),
         touching=False),
    case("hertz_oblique_stick",
         "the oblique stick with the Hertz spring and unequal discs",
         law(**PAPER, damping={"zeta": 0.5}, normal="hertz"),
         disc(3.0, 2.0, 0.45, vx=0.02, vy=-0.04), disc(3.45, 2.75, 0.5, vx=-0.06, vy=0.02), xi=-0.0002),
    case("hertz_slide_cap_on_elastic",
         "spring beyond the cap with the cap on the Hertz force alone",
         law(**PAPER, damping={"zeta": 0.8}, coulomb="elastic", normal="hertz"),
         disc(0.0, 0.0, 0.5, vx=0.2), disc(0.3, 0.9, 0.5, vx=0.1, vy=-0.3), xi=0.08),
    case("hertz_static_slide",
         "at rest with a spring beyond the cap: slides at mu f(delta) of the Hertz spring",
         law(**PAPER, damping={"zeta": 1.0}, normal="hertz"),
         disc(1.0, 1.0, 0.5), disc(1.7, 1.68, 0.55), xi=-0.1),
    case("hertz_static_on_fixed_disc",
         "mobile i at rest on a fixed j, Hertz spring, spring inside the cap",
         law(**PAPER, damping={"zeta": 1.0}, normal="hertz"),
         disc(7.0, 1.9, 0.5), disc(7.2, 1.0, 0.45, fixed=True), xi=0.0004),
    case("hertz_mindlin_static_on_fixed_disc",
         "the same with Mindlin's k_t(delta) = 1.5 k_t sqrt(delta / (R_i + R_j)), spring inside the cap",
         law(**PAPER, damping={"zeta": 1.0}, normal="hertz", tangential="mindlin"),
         disc(7.0, 1.9, 0.5), disc(7.2, 1.0, 0.45, fixed=True), xi=0.004),
    case("trapezoid_stick",
         "the oblique stick with the trapezoid spring: xi + (v_t(t) + v_t) dt / 2",
         law(**PAPER, damping={"zeta": 0.5}, spring="trapezoid"),
         disc(3.0, 2.0, 0.5, vx=0.1, vy=-0.2), disc(3.55, 2.8, 0.5, vx=-0.3, vy=0.1), xi=-0.002,
         vt_previous=0.45),
    case("trapezoid_first_evaluation",
         "a new contact under the trapezoid spring: v_t(t) = v_t (the rectangle for one step), "
         "whatever the record holds",
         law(**PAPER, damping={"zeta": 0.5}, spring="trapezoid"),
         disc(3.0, 2.0, 0.5, vx=0.1, vy=-0.2), disc(3.55, 2.8, 0.5, vx=-0.3, vy=0.1),
         touching=False, vt_previous=-0.7),
    case("trapezoid_slide",
         "spring beyond the cap with the trapezoid: slides at mu N, v_t kept for the next step",
         law(**PAPER, damping={"zeta": 0.8}, spring="trapezoid"),
         disc(0.0, 0.0, 0.5, vx=0.2), disc(0.3, 0.9, 0.5, vx=0.1, vy=-0.3), xi=0.08,
         vt_previous=-2.0),
    case("trapezoid_rotating_radius_lever",
         "spins with arms R and the trapezoid: v_t(t) of the opposite sign nearly cancels",
         law(**PAPER, damping={"zeta": 0.3}, lever="radius", spring="trapezoid"),
         disc(5.0, 5.0, 0.4, w=3.0), disc(5.0 + 0.35, 5.0 + 0.6, 0.3, w=-1.5), xi=0.001,
         dt_inc=2e-3, vt_previous=1.25),
    case("trapezoid_apart_forgets_v_t",
         "the gap has opened under the trapezoid: the spring, flag and v_t(t) are reset",
         law(**PAPER, damping={"zeta": 1.0}, spring="trapezoid"),
         disc(0.0, 0.0, 0.5, vx=-0.1), disc(1.01, 0.0, 0.5, vx=0.1), xi=0.01, vt_previous=0.3),
]


def yaml_value(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return repr(v)  # shortest string that reads back to the same double
    if isinstance(v, str):
        return '"' + v.replace('"', '\\"') + '"'
    raise TypeError(v)


def yaml_block(d, indent):
    lines = []
    for k, v in d.items():
        if isinstance(v, dict):
            lines.append(" " * indent + k + ":")
            lines.extend(yaml_block(v, indent + 2))
        else:
            lines.append(" " * indent + k + ": " + yaml_value(v))
    return lines


def main():
    out = ["# Cases of the contact law (lib/dem/contact_law.cpp) with their expected outcome.",
           "# Written by contact_law_cases.py from the stated physics; do not edit by hand.",
           "# Force on j (i gets the opposite), torques on i and j, f_n after clipping, f_t",
           "# along t = (-n_y, n_x), xi the spring after the evaluation.",
           "cases:"]
    for c in CASES:
        body = dict(c)
        body["expected"] = expected(c)
        block = yaml_block(body, 4)
        block[0] = "  - " + block[0][4:]
        out.extend(block)
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "contact_law_cases.yaml")
    with open(path, "w") as f:
        f.write("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
