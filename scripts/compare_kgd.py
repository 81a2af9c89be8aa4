#!/usr/bin/env python3
"""A coupled KGD run against the reference at its own toughness K (scripts/kgd_reference.py).

Reads a result file (history: time, fluid/fracture_volume_m2, fluid/injection_pressure_pa,
fluid/mean_pressure_pa, solid/crack_span_m, solid/wellbore_opening_m; solid/traction_free_span_m
where the run has it) and its scene (from the
file, or --scene), computes K = K' / (E'^3 mu' Q0)^(1/4) from the scene's first material,
fracture law and fluid (mu = rho nu, or viscosity_pa_s), and compares each window with the
self-similar solution at the time t* = V / Q0 at which the reference crack holds the run's
fracture volume V (no time, no injection history: a notched run and the reference compare at
equal volume, as the toughness comparison of PHYSICS §4 does). The toughness vertex at the same
volume is printed beside it. The mean pressure is compared with the reference's mean over the
length and (vol.) over the fluid's volume: the LB's cell average lies between the two
weightings, the lubrication fluid's is over the length. The half-length is half the
tip-to-tip span, which holds the process zone; the traction-free half-length (the elements
failed at every Gauss point) is the zone's other end, and an LEFM crack of the same compliance
has its tip between the two.

Usage: compare_kgd.py RESULT.h5 [--scene SCENE.toml] [--every N] [--json]
"""

import argparse
import json
import math
import os
import sys
import tomllib

import h5py

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import kgd_reference  # noqa: E402


def constants(scene):
    mat = scene["solid"]["material"][0]
    frac = scene["solid"]["fracture"][0]
    fluid = scene["fluid"]
    e_prime = mat["youngs_modulus_pa"] / (1.0 - mat["poisson_ratio"] ** 2)
    k_ic = math.sqrt(e_prime * frac["phi_n_j_per_m2"])
    if "viscosity_pa_s" in fluid:
        mu = fluid["viscosity_pa_s"]
    else:
        mu = fluid["viscosity_m2_per_s"] * fluid.get("density_kg_per_m3", 1000.0)
    q0 = fluid["injection_rate_m2_per_s"]
    k_prime = 4.0 * math.sqrt(2.0 / math.pi) * k_ic
    K = k_prime / (e_prime ** 3 * 12.0 * mu * q0) ** 0.25
    return {"e_prime": e_prime, "k_ic": k_ic, "k_prime": k_prime, "mu_prime": 12.0 * mu, "q0": q0, "K": K}


def reference_at_volume(c, f, volume_m2):
    """The reference crack (factors f at the scene's K) when it holds volume_m2: t* = V / Q0."""
    t_star = volume_m2 / c["q0"]
    L = (c["e_prime"] * c["q0"] ** 3 * t_star ** 4 / c["mu_prime"]) ** (1.0 / 6.0)
    W = (c["mu_prime"] * c["q0"] ** 3 * t_star ** 2 / c["e_prime"]) ** (1.0 / 6.0)
    P = (c["mu_prime"] * c["e_prime"] ** 2 / t_star) ** (1.0 / 3.0)
    return {"l": f["gamma"] * L, "w0": f["omega0"] * W, "p0": f["pi0"] * P, "pm": f["pi_mean"] * P,
            "pm_volume": f["pi_mean_volume"] * P}


def compare_window(c, f, history, i):
    """Errors of window i of a run's history (flat column names) against the reference and,
    for the length and the wellbore pressure, the toughness vertex at the same volume."""
    V = float(history["fluid/fracture_volume_m2"][i])
    ref = reference_at_volume(c, f, V)
    l_k = (c["e_prime"] * V / (2.0 * math.sqrt(math.pi) * c["k_ic"])) ** (2.0 / 3.0)
    p_k = c["k_ic"] / math.sqrt(math.pi * l_k)
    run = {"l": 0.5 * history["solid/crack_span_m"][i], "w0": history["solid/wellbore_opening_m"][i],
           "p0": history["fluid/injection_pressure_pa"][i], "pm": history["fluid/mean_pressure_pa"][i]}
    row = {"t_s": float(history["time_s"][i]), "volume_m2": V,
           **{f"{k}_error": float(run[k] / ref[k] - 1.0) for k in run},
           "pm_volume_error": float(run["pm"] / ref["pm_volume"] - 1.0),
           "l_error_vs_k_vertex": float(run["l"] / l_k - 1.0), "p0_error_vs_k_vertex": float(run["p0"] / p_k - 1.0)}
    if "solid/traction_free_span_m" in history:
        row["l_free_error"] = float(0.5 * history["solid/traction_free_span_m"][i] / ref["l"] - 1.0)
    return row


COLUMNS = ("time_s", "fluid/fracture_volume_m2", "fluid/injection_pressure_pa", "fluid/mean_pressure_pa",
           "solid/crack_span_m", "solid/wellbore_opening_m")
OPTIONAL_COLUMNS = ("solid/traction_free_span_m",)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("result")
    ap.add_argument("--scene")
    ap.add_argument("--every", type=int, default=10)
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    with h5py.File(args.result, "r") as f:
        text = open(args.scene).read() if args.scene else f["scene"][()].decode()
        history = {k: f["history"][k][:] for k in COLUMNS + OPTIONAL_COLUMNS if k in f["history"]}
        missing = [k for k in COLUMNS if k not in history]
        if missing:
            sys.exit(f"compare_kgd.py: {args.result} has no history column {', '.join(missing)} (not a KGD run?)")
    c = constants(tomllib.loads(text))
    f = kgd_reference.extrapolated([c["K"]])[0]
    rows = [compare_window(c, f, history, i) for i in range(0, len(history["time_s"]), max(args.every, 1))]
    if args.json:
        print(json.dumps({"K": c["K"], "reference": f, "rows": rows}, indent=1))
        return
    print(f"K = {c['K']:.4g}; reference factors gamma {f['gamma']:.4f}, Omega0 {f['omega0']:.4f}, "
          f"Pi0 {f['pi0']:.4f}, mean Pi {f['pi_mean']:.4f}")
    free = "l_free_error" in rows[0] if rows else False
    print("   t (s) |   l err |" + (" l free err |" if free else "") +
          "  w0 err |  p0 err | mean p err | (vol.) | (K-vertex: l err, p0 err)")
    for r in rows:
        print(f"{r['t_s']:8.3f} | {100 * r['l_error']:+6.2f}% |" + (f" {100 * r['l_free_error']:+9.2f}% |" if free else "") +
              f" {100 * r['w0_error']:+6.2f}% | {100 * r['p0_error']:+6.2f}% | "
              f"{100 * r['pm_error']:+9.2f}% | {100 * r['pm_volume_error']:+5.2f}% | ({100 * r['l_error_vs_k_vertex']:+.2f}%, {100 * r['p0_error_vs_k_vertex']:+.2f}%)")


if __name__ == "__main__":
    main()
