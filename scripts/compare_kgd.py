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

With --cohesive, the solid is also compared at each wall snapshot with an exact cohesive crack
(scripts/cohesive_crack_reference.py: the same E', PPR law and notch, the run's volume) under the
run's own measured wall pressure, in shape (p(x) over the fluid's mean pressure) — the fluid's
viscous drop and source included — so that the comparison isolates the solid: traction-free
half-length, half span, wellbore opening and the pressure level the crack needs at that volume.
--check makes the exit status 1 when a snapshot after the first failure ahead of the notch
leaves the bounds argued in COHESIVE_BOUNDS below.

Both comparisons are at the solid's small-strain crack volume by default (--volume: VOLUME_COLUMN
below says why); --csv writes the rows as a table to open or plot.

`--self-test` checks the measured load shape on a hand-made snapshot (in the default suite).

Usage: compare_kgd.py RESULT.h5 [--scene SCENE.toml] [--every N] [--volume {solid,fluid}] [--json] [--csv OUT.csv]
                      [--cohesive [--check] [--element-size H]]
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
import cohesive_crack_reference  # noqa: E402
import numpy as np  # noqa: E402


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


# The volume a run is compared at: by default the solid's own small-strain crack volume
# (solid/crack_volume_m2, the integral of the opening over the crack) — the volume of the linear
# theory both references solve; with --volume fluid, the fluid's (the area its walls enclose,
# deformed). They differ by the crack faces' stretch, O(p / E'): the fluid's is 1.5-1.7 % smaller
# in kgd_verification's gel (docs/solid.md), which at a fixed error in the crack moves the
# length by 2/3 of it, the opening by 1/3 and the pressure by -1/3 (l ~ V^(2/3), w ~ V^(1/3),
# p ~ V^(-1/3) at a fixed toughness).
VOLUME_COLUMN = {"fluid": "fluid/fracture_volume_m2", "solid": "solid/crack_volume_m2"}


def compare_window(c, f, history, i, volume="solid"):
    """Errors of window i of a run's history (flat column names) against the reference and,
    for the length and the wellbore pressure, the toughness vertex at the same volume (the
    fluid's or the solid's: VOLUME_COLUMN)."""
    V = float(history[VOLUME_COLUMN[volume]][i])
    ref = reference_at_volume(c, f, V)
    l_k = (c["e_prime"] * V / (2.0 * math.sqrt(math.pi) * c["k_ic"])) ** (2.0 / 3.0)
    p_k = c["k_ic"] / math.sqrt(math.pi * l_k)
    run = {"l": 0.5 * history["solid/crack_span_m"][i], "w0": history["solid/wellbore_opening_m"][i],
           "p0": history["fluid/injection_pressure_pa"][i], "pm": history["fluid/mean_pressure_pa"][i]}
    row = {"t_s": float(history["time_s"][i]), "volume_m2": V, "l_k_vertex_m": l_k,
           **{f"{k}_error": float(run[k] / ref[k] - 1.0) for k in run},
           "pm_volume_error": float(run["pm"] / ref["pm_volume"] - 1.0),
           "l_error_vs_k_vertex": float(run["l"] / l_k - 1.0), "p0_error_vs_k_vertex": float(run["p0"] / p_k - 1.0)}
    if "solid/traction_free_span_m" in history:
        row["l_free_error"] = float(0.5 * history["solid/traction_free_span_m"][i] / ref["l"] - 1.0)
    return row


def add_equivalent_length(rows, scene, c, f, history, every):
    """The LEFM-equivalent half-length of each row: the traction-free half-length times a_K /
    b(V), where b(V) is the traction-free half-length of the exact cohesive crack of the same
    volume, law and notch under a uniform pressure (cohesive_crack_reference.py; b / a_K is
    smooth in V, so it is solved at 24 volumes and interpolated), against the reference's l.
    The traction-free half-length is solid/critical_opening_span_m where the run has it (where
    the opening falls through delta_n, interpolated between facet ends — as the exact crack's b
    is measured), else solid/traction_free_span_m (the facets failed at every Gauss point: steps
    of one facet); with both, the facet one is kept as l_equivalent_facet_error.
    Rows before the crack has failed past the notch get none. The viscous reference and the
    cohesive one are combined to first order: the cross term, the viscous share (1 %) times the
    zone's (5 %), is 0.05 %."""
    measures = [(k, name) for k, name in (("solid/critical_opening_span_m", "l_equivalent"),
                                          ("solid/traction_free_span_m", "l_equivalent_facet")) if k in history]
    if not rows or not measures:
        return
    if len(measures) == 1:
        measures = [(measures[0][0], "l_equivalent")]
    solid = scene["solid"]
    if not solid.get("notch") or not solid.get("fracture"):
        return
    frac, notch = solid["fracture"][0], solid["notch"][0]
    a0 = 0.5 * abs(notch["to"][0] - notch["from"][0])
    law = cohesive_crack_reference.CohesiveLaw(frac["sigma_max_pa"], frac["phi_n_j_per_m2"], frac.get("alpha", 2.0))
    volumes = np.array([r["volume_m2"] for r in rows])
    samples = np.geomspace(volumes.min(), volumes.max(), 24) if volumes.max() > volumes.min() else volumes[:1]
    refs = cohesive_crack_reference.solve_volumes(c["e_prime"], law, [float(v) for v in samples], notch_half_length_m=a0)
    ratio = np.array([r["traction_free_half_length_m"] / r["lefm_half_length_m"] for r in refs])
    for k, r in enumerate(rows):
        V = r["volume_m2"]
        l_k = (c["e_prime"] * V / (2.0 * math.sqrt(math.pi) * c["k_ic"])) ** (2.0 / 3.0)
        b = float(np.interp(V, samples, ratio))
        for column, name in measures:
            free = 0.5 * float(history[column][k * every])
            if free <= a0 or b * l_k <= a0:
                continue  # the FEM's or the exact crack's zone still ends on the notch
            l_eq = free / b
            r[name + "_error"] = l_eq / reference_at_volume(c, f, V)["l"] - 1.0
            r[name + "_error_vs_k_vertex"] = l_eq / l_k - 1.0


COLUMNS = ("time_s", "fluid/fracture_volume_m2", "fluid/injection_pressure_pa", "fluid/mean_pressure_pa",
           "solid/crack_span_m", "solid/wellbore_opening_m")
OPTIONAL_COLUMNS = ("solid/traction_free_span_m", "solid/critical_opening_span_m", "solid/crack_volume_m2")


# The FEM crack against the exact cohesive crack under the same load and volume (--cohesive),
# from the shares measured apart (docs/solid.md, docs/results.md):
#   m: the T3 mesh's stiffness. A conforming displacement FEM is never more compliant than the
#     exact solid, so m >= 0; at 1 mm the notch alone opens 1.36 % less than Sneddon's crack on
#     the shipped (thinned) mesh (1.29 % on the structured grid it replaced; measured 2026-12-22,
#     Newton, linear), and that bounds m at h <= 1 mm (taken to grow as h above). At a fixed volume it raises the
#     pressure by m/3, lowers the opening by 2m/3 and lengthens the crack by 2m/3 (p ~ E'^(1/3),
#     w ~ E'^(-2/3), l ~ E'^(2/3) at a fixed K_Ic and V);
#   c = 1.3 %: the tip-force criterion's apparent toughness at 1 mm (K_V within 1.3 % of K_Ic in
#     the solid alone, LefmPrenotch): p moves by 4c/3, w0 by 2c/3, l by 2c/3, either way;
#   the traction-free half-length is a facet's end: the point where the opening reaches delta_n
#     lies between the last failed facet's outer Gauss point (0.211 h inside its end) and the next
#     facet's (0.789 h beyond it);
#   the LB averages its cells, weighting by the opening: up to +0.38 % on the mean pressure.
MESH_STIFFNESS_AT_1MM, CRITERION_K, CELL_WEIGHTING = 0.0136, 0.013, 0.0038


def cohesive_bounds(element_size_m, half_length_m):
    m, c = MESH_STIFFNESS_AT_1MM * max(1.0, element_size_m / 1e-3), CRITERION_K
    h_over_l = element_size_m / half_length_m
    return {"p": (-4 * c / 3, m / 3 + 4 * c / 3 + CELL_WEIGHTING),
            "w0": (-2 * m / 3 - 2 * c / 3, 2 * c / 3),
            "l_free": (-2 * c / 3 - 0.789 * h_over_l, 2 * m / 3 + 2 * c / 3 + 0.211 * h_over_l)}


def measured_shape(snapshot, mean_pressure_pa, bin_m):
    """The wall pressure along the crack over the fluid's mean: both faces and both wings
    averaged in bins of bin_m by |x| (the crack lies on y = 0), over the wetted segments only —
    a dry branch (facets inserted off the path at the notch's end, which carry no load) would
    otherwise put zeros into its bins (measured: a bin at 0.0 at x = 0.052 m moved the exact
    crack's pressure by 1.3 %, 2026-12-22)."""
    wetted = snapshot["wetted"][:].astype(bool) if "wetted" in snapshot else slice(None)
    xy, seg, p = snapshot["xy"][:], snapshot["segments"][:][wetted], snapshot["pressure_pa"][:][wetted]
    x = np.abs(0.5 * (xy[seg[:, 0], 0] + xy[seg[:, 1], 0]))
    bins = np.round(x / bin_m).astype(int)
    keys = np.unique(bins)
    return keys * bin_m, np.array([p[bins == k].mean() for k in keys]) / mean_pressure_pa


def cohesive_comparison(result, scene, element_size_m, every, volume="solid"):
    """Per wall snapshot (every `every`-th): the run against the cohesive crack under its own
    measured load shape at its volume (the solid's or the fluid's: VOLUME_COLUMN)."""
    solid = scene["solid"]
    mat, frac, notch = solid["material"][0], solid["fracture"][0], solid["notch"][0]
    e_prime = mat["youngs_modulus_pa"] / (1.0 - mat["poisson_ratio"] ** 2)
    a0 = 0.5 * abs(notch["to"][0] - notch["from"][0])
    law = cohesive_crack_reference.CohesiveLaw(frac["sigma_max_pa"], frac["phi_n_j_per_m2"], frac.get("alpha", 2.0))
    h = result["history"]
    t = h["time_s"][:]
    columns = {k: h[k][:] for k in (VOLUME_COLUMN[volume], "fluid/mean_pressure_pa", "solid/crack_span_m",
                                      "solid/traction_free_span_m", "solid/wellbore_opening_m",
                                      "solid/critical_opening_span_m") if k in h}
    picked, volumes, shapes = [], [], []
    for name in sorted(result["fields/walls"].keys())[::max(every, 1)]:
        snap = result["fields/walls"][name]
        i = int(np.argmin(np.abs(t - snap.attrs["time_s"])))
        if not columns["fluid/mean_pressure_pa"][i] > 0 or not np.any(snap["pressure_pa"][:] > 0):
            continue  # before the fluid has loaded the walls
        picked.append(i)
        volumes.append(float(columns[VOLUME_COLUMN[volume]][i]))
        shapes.append(measured_shape(snap, columns["fluid/mean_pressure_pa"][i], 0.5 * element_size_m))
    refs = cohesive_crack_reference.solve_volumes(e_prime, law, volumes, notch_half_length_m=a0, pressure_shapes=shapes)
    rows = []
    for i, r in zip(picked, refs):
        free_ref = max(a0, r["traction_free_half_length_m"])  # the notch carries no cohesion
        free = 0.5 * columns["solid/traction_free_span_m"][i]
        rows.append({"t_s": float(t[i]), "volume_m2": float(columns[VOLUME_COLUMN[volume]][i]),
                     "reference_free_half_length_m": free_ref, "reference_half_span_m": r["half_span_m"],
                     "grown": bool(free > a0 + 0.5 * element_size_m),
                     "l_free_error": free / free_ref - 1.0,
                     **({"l_critical_error": 0.5 * columns["solid/critical_opening_span_m"][i] / free_ref - 1.0}
                        if "solid/critical_opening_span_m" in columns else {}),
                     "span_error": 0.5 * columns["solid/crack_span_m"][i] / r["half_span_m"] - 1.0,
                     "w0_error": columns["solid/wellbore_opening_m"][i] / r["opening_at_x0_m"] - 1.0,
                     "p_error": columns["fluid/mean_pressure_pa"][i] / r["pressure_pa"] - 1.0,
                     "bounds": cohesive_bounds(element_size_m, free_ref)})
    return rows


def check_cohesive(rows):
    """The first snapshot after the first failure ahead of the notch outside its bounds, or None."""
    compared = [r for r in rows if r["grown"]]
    if not compared:
        return "no snapshot after the crack failed past the notch"
    for r in compared:
        for k, (lo, hi) in r["bounds"].items():
            e = r[f"{k}_error"]
            if not lo <= e <= hi:
                return f"t = {r['t_s']:.4f} s: {k} error {100 * e:+.2f} % outside [{100 * lo:+.2f} %, {100 * hi:+.2f} %]"
    return None


def write_csv(path, rows):
    """The rows' scalar entries as columns (in the order they first appear; nan where a row has
    none, e.g. the LEFM-equivalent length before the crack has failed past the notch)."""
    keys = []
    for r in rows:
        keys += [k for k, v in r.items() if isinstance(v, (int, float)) and k not in keys]
    with open(path, "w") as out:
        out.write(",".join(keys) + "\n")
        for r in rows:
            out.write(",".join(repr(float(r[k])) if k in r else "nan" for k in keys) + "\n")


def confining_normal_stress(scene):
    """The solid's initial stress (solid.initial_stress_pa = [sxx, syy, sxy], tension positive)
    normal to the first notch, s_nn = n.S.n: a crack opens under the net pressure p + s_nn, which
    is what the reference's pressure is (0 without an initial stress)."""
    solid = scene.get("solid", {})
    s0 = solid.get("initial_stress_pa")
    if not s0 or not solid.get("notch"):
        return 0.0
    a, b = solid["notch"][0]["from"], solid["notch"][0]["to"]
    d = np.array([b[0] - a[0], b[1] - a[1]], dtype=float)
    d /= np.linalg.norm(d)
    n = np.array([-d[1], d[0]])
    S = np.array([[s0[0], s0[2]], [s0[2], s0[1]]], dtype=float)
    return float(n @ S @ n)


def self_test():
    """measured_shape on a hand-made wall snapshot: both faces and wings binned by |x|, and a dry
    branch off the path (zero pressure, not wetted) left out. Exit status 1 on a failure."""
    # A crack on y = 0 from -2 to 2 in unit segments, each face with pressure 2 - |x_mid| / 2,
    # and a dry pair of segments off the path at x = 1.5, y = 0.5.
    xs = np.arange(-2.0, 2.01, 1.0)
    xy, segments, pressure, wetted = [], [], [], []
    for y in (1e-3, -1e-3):
        base = len(xy)
        xy += [[x, y] for x in xs]
        for k in range(len(xs) - 1):
            segments.append([base + k, base + k + 1])
            pressure.append(2.0 - abs(0.5 * (xs[k] + xs[k + 1])) / 2.0)
            wetted.append(1.0)
    base = len(xy)
    xy += [[1.0, 0.0], [1.5, 0.5], [2.0, 0.0]]
    segments += [[base, base + 1], [base + 1, base + 2]]
    pressure += [0.0, 0.0]
    wetted += [0.0, 0.0]
    snap = {"xy": np.array(xy), "segments": np.array(segments), "pressure_pa": np.array(pressure),
            "wetted": np.array(wetted)}
    x, g = measured_shape(snap, 2.0, 1.0)
    # |x_mid| = 0.5 -> bin 0 (numpy rounds half to even), 1.5 -> bin 2; the dry segments'
    # midpoints, 1.25 and 1.75, would add a bin 1 of zeros and lower bin 2.
    confined = {"solid": {"initial_stress_pa": [-3.0, -2.0, 0.5], "notch": [{"from": [-1.0, 0.0], "to": [1.0, 0.0]}]}}
    checks = [("confining stress normal to a notch along x", confining_normal_stress(confined), -2.0),
              ("none without an initial stress", confining_normal_stress({"solid": {}}), 0.0),
              ("bins", list(np.round(x, 9)), [0.0, 2.0]),
              ("shape at the wellbore bin", round(float(g[0]), 9), 0.875),
              ("shape at the outer bin (the dry branch left out)", round(float(g[1]), 9), 0.625)]
    failed = 0
    for name, got, want in checks:
        ok = got == want
        failed += not ok
        print(f"{'ok  ' if ok else 'FAIL'} {name}: {got} (expected {want})")
    return failed


def main():
    if "--self-test" in sys.argv[1:]:
        sys.exit(1 if self_test() else 0)
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("result")
    ap.add_argument("--scene")
    ap.add_argument("--every", type=int, default=10)
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--cohesive", action="store_true", help="the solid against the exact cohesive crack under the run's load")
    ap.add_argument("--check", action="store_true", help="with --cohesive: exit status 1 outside the bounds")
    ap.add_argument("--element-size", type=float, help="the mesh's element size along the crack (default: solid.mesh.fine_size_m)")
    ap.add_argument("--snapshots-every", type=int, default=2)
    ap.add_argument("--volume", choices=sorted(VOLUME_COLUMN), default="solid",
                    help="compare at the solid's small-strain crack volume (default) or the fluid's")
    ap.add_argument("--csv", help="also write the rows to this file (a header line, then one line per row)")
    args = ap.parse_args()
    volume_column = VOLUME_COLUMN[args.volume]
    with h5py.File(args.result, "r") as f:
        text = open(args.scene).read() if args.scene else f["scene"][()].decode()
        history = {k: f["history"][k][:] for k in COLUMNS + OPTIONAL_COLUMNS if k in f["history"]}
        if volume_column not in history:
            sys.exit(f"compare_kgd.py: {args.result} has no {volume_column} (--volume {args.volume}; "
                     "the solid reports it since 2026-12-22): compare at the fluid's with --volume fluid")
        missing = [k for k in COLUMNS if k not in history]
        if missing:
            sys.exit(f"compare_kgd.py: {args.result} has no history column {', '.join(missing)} (not a KGD run?)")
        s_nn = confining_normal_stress(tomllib.loads(text))
        if s_nn != 0.0:
            # The fluid's pressures are absolute; the reference's is the net pressure p + s_nn.
            if args.cohesive:
                sys.exit("compare_kgd.py: --cohesive does not take the solid's initial stress into account yet")
            print(f"compare_kgd.py: the solid's initial stress normal to the notch is {s_nn:g} Pa: the "
                  "fluid's pressures are compared as net pressures p + s_nn", file=sys.stderr)
            for k in ("fluid/injection_pressure_pa", "fluid/mean_pressure_pa"):
                history[k] = history[k] + s_nn
        if args.cohesive:
            scene = tomllib.loads(text)
            h = args.element_size or scene["solid"]["mesh"].get("fine_size_m")
            if not (h and h > 0):
                sys.exit("compare_kgd.py: --cohesive needs the element size along the crack: give --element-size")
            if "fields" not in f or "walls" not in f["fields"] or "solid/traction_free_span_m" not in history:
                sys.exit(f"compare_kgd.py: {args.result} has no wall snapshots or no solid/traction_free_span_m: "
                         "--cohesive needs both")
            try:
                rows = cohesive_comparison(f, scene, h, args.snapshots_every, args.volume)
            except RuntimeError as e:  # the exact crack's Newton: its message names the volume
                sys.exit(f"compare_kgd.py: --cohesive: {e}")
    if args.cohesive:
        verdict = check_cohesive(rows)
        if args.csv:
            write_csv(args.csv, rows)
        if args.json:
            print(json.dumps({"rows": rows, "verdict": verdict}, indent=1))
        else:
            print(f"the solid against the exact cohesive crack under the run's own load (h = {h:g} m); * = compared")
            print("   t (s) | l free err | bounds          | span err |  w0 err | bounds          |   p err | bounds"
                  "          | l crit err (interpolated)")
            for r in rows:
                b = r["bounds"]
                fmt = lambda k: f"[{100 * b[k][0]:+.2f}, {100 * b[k][1]:+.2f}]"
                print(f"{r['t_s']:8.3f}{'*' if r['grown'] else ' '}| {100 * r['l_free_error']:+9.2f}% | {fmt('l_free'):15s} |"
                      f" {100 * r['span_error']:+7.2f}% | {100 * r['w0_error']:+6.2f}% | {fmt('w0'):15s} | {100 * r['p_error']:+6.2f}% | {fmt('p'):15s}"
                      + (f" | {100 * r['l_critical_error']:+7.2f}%" if "l_critical_error" in r else ""))
            print("within the bounds" if verdict is None else f"OUTSIDE: {verdict}")
        if args.check and verdict is not None:
            sys.exit(1)
        return
    c = constants(tomllib.loads(text))
    f = kgd_reference.extrapolated([c["K"]])[0]
    rows = [compare_window(c, f, history, i, args.volume) for i in range(0, len(history["time_s"]), max(args.every, 1))]
    try:
        add_equivalent_length(rows, tomllib.loads(text), c, f, history, max(args.every, 1))
    except RuntimeError as e:
        sys.exit(f"compare_kgd.py: the LEFM-equivalent length: {e}")
    if args.csv:
        write_csv(args.csv, rows)
    if args.json:
        print(json.dumps({"K": c["K"], "reference": f, "rows": rows}, indent=1))
        return
    print(f"K = {c['K']:.4g}; reference factors gamma {f['gamma']:.4f}, Omega0 {f['omega0']:.4f}, "
          f"Pi0 {f['pi0']:.4f}, mean Pi {f['pi_mean']:.4f}")
    free = "l_free_error" in rows[0] if rows else False
    print("   t (s) |   l err |" + (" l free err | l equiv err |" if free else "") +
          "  w0 err |  p0 err | mean p err | (vol.) | (K-vertex: l err, p0 err)")
    for r in rows:
        eq = r.get("l_equivalent_error")
        eq = f" {100 * eq:+10.2f}% |" if eq is not None else "          — |"
        print(f"{r['t_s']:8.3f} | {100 * r['l_error']:+6.2f}% |" + (f" {100 * r['l_free_error']:+9.2f}% |{eq}" if free else "") +
              f" {100 * r['w0_error']:+6.2f}% | {100 * r['p0_error']:+6.2f}% | "
              f"{100 * r['pm_error']:+9.2f}% | {100 * r['pm_volume_error']:+5.2f}% | ({100 * r['l_error_vs_k_vertex']:+.2f}%, {100 * r['p0_error_vs_k_vertex']:+.2f}%)")


if __name__ == "__main__":
    main()
