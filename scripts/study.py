#!/usr/bin/env python3
"""The error-against-run-time study (issue 6): runs each rung of the verification ladder
(DESIGN §8) at four or more resolutions, records its error against the analytic solution and
its wall-clock time per process, and writes docs/error-vs-runtime.md with a table per rung,
the observed orders beside the expected ones, and docs/figures/error_vs_runtime.png.

The in-process rungs (PPR, Sneddon, Poiseuille, PSM walls) come from build/bin/hydrofrac-ladder-study;
the coupled rungs run real scenes (coupler + solid + fluid processes) varied from configs/.
Usage: scripts/study.py [--rungs a,b,...] (normally through scripts/study.sh, which builds)."""

import argparse
import csv
import io
import json
import math
import os
import re
import subprocess
import sys
import tomllib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import compare_kgd  # noqa: E402
import kgd_reference  # noqa: E402
from scene_edit import edit, read_result, run_scene  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
WORK = os.path.join(ROOT, "build", "study")


def log(msg):
    print("[study] " + msg, flush=True)


def in_process_rungs(names):
    """Rows from hydrofrac-ladder-study: one per (rung, resolution)."""
    exe = os.path.join(ROOT, "build", "bin", "hydrofrac-ladder-study")
    log("in-process rungs: " + (", ".join(names) if names else "all"))
    p = subprocess.run([exe] + names, capture_output=True, text=True, env=dict(os.environ, OMP_NUM_THREADS="1"))
    if p.returncode != 0:
        raise SystemExit("hydrofrac-ladder-study failed: " + p.stderr.strip())
    rows = []
    for r in csv.DictReader(io.StringIO(p.stdout)):
        rows.append({
            "rung": r["rung"], "resolution_name": r["resolution_name"], "resolution": float(r["resolution"]),
            "error_name": r["error_name"], "error": float(r["error"]), "expected_order": float(r["expected_order"]),
            "wall_s": float(r["wall_s"]), "processes": "1 (in-process)", "extra": {},
        })
    return rows


def run_with_enough_substeps(text, name, timeout_s):
    """Runs a scene; where the solid refuses the DR step and names the sub-step count it needs,
    runs it again with that count (a finer mesh needs more DR steps per LB step)."""
    for _ in range(3):
        code, wall, out, result = run_scene(ROOT, text, name, WORK, timeout_s)
        m = re.search(r"raise coupling.substeps to at least (\d+)", out)
        if code == 0 or not m:
            return code, wall, out, result
        n = int(m.group(1))
        log("  %s: the solid asks for %d DR sub-steps per LB step; running again" % (name, n))
        text = edit(text, {"coupling.substeps": n})
    return code, wall, out, result


def run_rung(text, name, timeout_s):
    """Runs one resolution of a coupled rung; its history and attributes, or stops the study."""
    code, _, out, result = run_with_enough_substeps(text, name, timeout_s)
    history, attrs = read_result(result)
    if code != 0 or history is None:
        raise SystemExit("%s failed (exit %s):\n%s" % (name, code, out[-2000:]))
    return history, attrs


def process_times(history, attrs):
    """Compute time of each solver process and the coupler's communication time [s]."""
    return {
        "solid compute [s]": float(history["solid/compute_s"].sum()) if "solid/compute_s" in history else 0.0,
        "fluid compute [s]": float(history["fluid/compute_s"].sum()) if "fluid/compute_s" in history else 0.0,
        "coupler comm [s]": float(attrs.get("comm_s", 0.0)),
    }


def coupled_pressurised_crack():
    """Coupled rung 1: a pre-inserted crack full of fluid at rest at p (the LB holds the pressure
    at the injection cell) must open as Sneddon's, w(0) = 4 p a / E'. The solid starts at the
    equilibrium under p and the run checks that the fluid's loads keep it there; the error is
    then the FEM's (first order in h, tests/verification/solid/sneddon_test.cpp)."""
    base = open(os.path.join(ROOT, "configs", "coupled_sneddon.toml")).read()
    scene = tomllib.loads(base)
    mat = scene["solid"]["material"][0]
    e_prime = mat["youngs_modulus_pa"] / (1 - mat["poisson_ratio"] ** 2)
    a = 0.1
    p = scene["fluid"]["injection_pressure_pa"]
    w_exact = 4 * p * a / e_prime
    rows = []
    for per_half_length in (5, 10, 20, 40):
        name = "pressurised_crack_%d" % per_half_length
        text = edit(base, {"run.end_time_s": 0.25, "run.output_interval_s": 0.25, "run.fields": False,
                           "solid.mesh.fine_size_m": a / per_half_length, "solid.loading.start_in_equilibrium": True})
        log("coupled pressurised crack, %d elements per half-length" % per_half_length)
        history, attrs = run_rung(text, name, 600)
        w = history["solid/wellbore_opening_m"][-1]
        rows.append({
            "rung": "coupled_pressurised_crack", "resolution_name": "elements per half-length",
            "resolution": per_half_length, "error_name": "|w(0) - 4 p a / E'| / w(0) exact", "expected_order": 1,
            "error": abs(w - w_exact) / w_exact, "wall_s": attrs["wall_s"], "processes": "3",
            "extra": dict(process_times(history, attrs), **{"max Mach": float(history["fluid/max_mach"].max())}),
        })
    return rows


def kgd_reference_rung(config, fluid_label):
    """Coupled rung 2: a KGD against the reference at the scene's own toughness K
    (scripts/kgd_reference.py; docs/kgd-reference.md), at the crack's own volume — configs/
    kgd_verification.toml (LB) or its lubrication twin, for 0.6 s at four element sizes along
    the crack path, compared at the end. The toughness vertex at the same volume (the rung's
    reference before the reference program) is kept beside it."""
    base = open(os.path.join(ROOT, "configs", config)).read()
    scene = tomllib.loads(base)
    c = compare_kgd.constants(scene)
    f = kgd_reference.extrapolated([c["K"]])[0]
    base_h_mm, base_substeps = 1e3 * scene["solid"]["mesh"]["fine_size_m"], scene["coupling"]["substeps"]
    rows = []
    # Element sizes that keep the notch (0.05 m) and the fine box (+-4 mm) on grid lines. The
    # stable DR step scales with h: below the scene's own h the sub-steps grow as 1 / h.
    for h_mm in (2.0, 1.0, 2.0 / 3.0, 0.5):
        name = "kgd_%s_%.0fum" % (fluid_label, 1e3 * h_mm)
        substeps = max(base_substeps, math.ceil(base_substeps * base_h_mm / h_mm - 1e-9))
        text = edit(base, {"run.end_time_s": KGD_END_S, "run.output_interval_s": KGD_END_S, "run.fields": False,
                           "solid.mesh.fine_size_m": h_mm * 1e-3, "coupling.substeps": substeps})
        log("KGD (%s), h = %.3g mm, %.1f s, K = %.3g" % (fluid_label, h_mm, KGD_END_S, c["K"]))
        history, attrs = run_rung(text, name, 1800)
        # At the solid's small-strain crack volume (compare_kgd.py's default: the linear theory's
        # volume; the fluid's deformed area is 1.5-1.7 % smaller in this gel, docs/solid.md).
        e = compare_kgd.compare_window(c, f, history, len(history["time_s"]) - 1)
        # The LEFM-equivalent half-length (compare_kgd.py): the traction-free half-length through
        # the exact cohesive crack of the same volume, at the last window — from the opening's
        # crossing of delta_n, and (beside it) from the whole facets failed.
        last = {k: v[-1:] for k, v in history.items()}
        equivalent = [{"volume_m2": e["volume_m2"]}]
        compare_kgd.add_equivalent_length(equivalent, scene, c, f, last, 1)
        # The same at the fluid's volume, as this rung compared before 2026-12-22.
        ef = compare_kgd.compare_window(c, f, history, len(history["time_s"]) - 1, "fluid")
        eq_f = [{"volume_m2": ef["volume_m2"]}]
        compare_kgd.add_equivalent_length(eq_f, scene, c, f, last, 1)
        at_fluid = {"at the fluid's volume: l_eq": eq_f[0].get("l_equivalent_error", float("nan")),
                    "w(0)": ef["w0_error"], "p(0)": ef["p0_error"], "mean p": ef["pm_error"]}
        rows.append({
            "rung": "kgd_reference_" + fluid_label, "resolution_name": "element size h [mm]", "resolution": 1 / h_mm,
            "resolution_label": "%.3g" % h_mm,
            "error_name": "|mean p / p_ref(V) - 1| (the fluid's mean pressure against the reference at K = %.3g and the "
                          "crack's volume)" % c["K"],
            "expected_order": 1, "error": abs(e["pm_error"]), "wall_s": attrs["wall_s"], "processes": "3",
            "extra": dict(process_times(history, attrs), **{
                "n_sc": substeps, "w(0) / w_ref - 1": e["w0_error"], "p(0) / p_ref - 1": e["p0_error"],
                "half span / l_ref - 1": e["l_error"],
                **({"traction-free / l_ref - 1": e["l_free_error"]} if "l_free_error" in e else {}),
                **({"LEFM-equivalent l / l_ref - 1": equivalent[0]["l_equivalent_error"]}
                   if "l_equivalent_error" in equivalent[0] else {}),
                **({"(from whole facets) / l_ref - 1": equivalent[0]["l_equivalent_facet_error"]}
                   if "l_equivalent_facet_error" in equivalent[0] else {}),
                "l / l_K(V) - 1 (vertex)": e["l_error_vs_k_vertex"], **at_fluid}),
        })
    return rows


def reference_pair(scheme, r):
    """Coupled rung 3: the reference pair (compliant slot + compressible reservoir, three
    processes; docs/reference-problem.md) against its closed form (V0 + K C) p + C p^2 / 2 = K Q t
    at T = 1 s, at r = K C / V0 and four coupling windows, under one scheme: the explicit
    scheme's lag against the implicit one's time error, at the cost of each."""
    base = open(os.path.join(ROOT, "configs", "reference_slot.toml")).read()
    scene = tomllib.loads(base)
    length, w0 = scene["solid"]["length_m"], scene["solid"]["opening_m"]
    c = length * scene["solid"]["compliance_m_per_pa"]
    v0 = length * w0
    k = r * v0 / c
    q = scene["fluid"]["injection_rate_m2_per_s"]
    b = v0 + k * c
    p_exact = (-b + math.sqrt(b * b + 2 * c * k * q * 1.0)) / c
    implicit = scheme != "serial-explicit"
    rows = []
    for dt in (8e-3, 4e-3, 2e-3, 1e-3):
        name = "reference_%s_r%g_%g" % (scheme, r, dt)
        changes = {"run.dt_s": dt, "run.end_time_s": 1.0, "run.fields": False, "coupling.scheme": scheme,
                   "coupling.substeps": 1, "solid.relaxation": 1.0, "fluid.bulk_modulus_pa": k}
        if implicit:
            changes.update({"coupling.acceleration": "iqn-ils", "coupling.walls_limit": 1e-8,
                            "coupling.loads_limit": 1e-8})
        log("reference pair, %s at r = %g, dt = %g s" % (scheme, r, dt))
        history, attrs = run_rung(edit(base, changes), name, 600)
        p = history["fluid/pressure_pa"][-1]
        extra = dict(process_times(history, attrs))
        if implicit:
            extra["iterations per window"] = float(history["coupler/iterations"].mean())
        rows.append({
            "rung": "reference_pair_%s_r%g" % (scheme, r), "resolution_name": "windows per second",
            "resolution": 1 / dt, "error_name": "|p(1 s) - p_exact| / p_exact (closed form)", "expected_order": 1,
            "error": abs(p / p_exact - 1), "wall_s": attrs["wall_s"], "processes": "3", "extra": extra,
        })
    return rows


KGD_END_S = 0.6
RUNGS = {
    "in_process": None,
    "coupled_pressurised_crack": coupled_pressurised_crack,
    "kgd_reference_lb": lambda: kgd_reference_rung("kgd_verification.toml", "lb"),
    "kgd_reference_lubrication": lambda: kgd_reference_rung("kgd_verification_lubrication.toml", "lubrication"),
    "reference_pair_explicit": lambda: reference_pair("serial-explicit", 0.5),
    "reference_pair_implicit": lambda: reference_pair("serial-implicit", 0.5) + reference_pair("serial-implicit", 1000),
}


def observed_orders(rows):
    """Order between successive resolutions, log(e_{i-1} / e_i) / log(n_i / n_{i-1}), and the
    slope of error against run time, -log(e_{i-1} / e_i) / log(t_i / t_{i-1})."""
    out = [("", "")]
    for a, b in zip(rows, rows[1:]):
        if a["error"] > 0 and b["error"] > 0:
            order = math.log(a["error"] / b["error"]) / math.log(b["resolution"] / a["resolution"])
            # The slope needs run times that differ: coupled runs at the coarsest resolutions cost
            # about the processes' start-up, whatever the resolution.
            slope = ("%.2f" % (math.log(a["error"] / b["error"]) / math.log(b["wall_s"] / a["wall_s"]))
                     if b["wall_s"] > 1.2 * a["wall_s"] else "- (same run time)")
            out.append(("%.2f" % order, slope))
        else:
            out.append(("-", "-"))
    return out


NOTES = {
    "ppr_mode_I": "One PPR point driven to failure in N increments (trapezoid rule for the work). "
                  "First order: the kinks at the end of the penalty branch and at the final width cost "
                  "(increment x traction jump).",
    "ppr_mode_II": "As mode I, tangential.",
    "ppr_mixed": "Proportional path at 0.8 rad with phi_n = phi_t (closed form: the work is phi).",
    "sneddon": "Direct solve on graded T3 meshes; error of the opening over |x| <= a/2. About first order: "
               "T3 near the sqrt tip singularity (tests/verification/solid/sneddon_test.cpp).",
    "poiseuille": "BGK, tau* = 0.8, half-way bounce-back; second order.",
    "psm_fractional_walls": "Partially saturated rows (eps = 0.25, 0.5, 0.75) as walls; flow rate against the "
                            "effective width. A fixed wall-position error of a fraction of a cell gives first order.",
    "coupled_pressurised_crack": "Three processes; fluid at rest at p holds a pre-inserted crack at Sneddon's "
                                 "opening (solid started at that equilibrium, the LB's loads then carry it). The error "
                                 "is the FEM's; the fluid's Mach number stays near zero (column max Mach).",
    "kgd_reference_lb": "Three processes, configs/kgd_verification.toml (tip-force insertion, the gel's real "
                        "density, a 4 m square) for 0.6 s at four element sizes along the path (LB dx 0.4 mm in all; "
                        "n_sc grows as 1 / h below 1 mm for a stable DR step), compared at the end with the KGD "
                        "reference at the scene's K = 4.12 and the crack's own volume — the solid's small-strain one, "
                        "the linear theory's (the fluid's deformed area is 1.5-1.7 % smaller; its errors are beside "
                        "them) (scripts/kgd_reference.py). The "
                        "error is the mean pressure's. The half span holds the process zone and the traction-free "
                        "half-length none of it: the reference's LEFM length lies between them (docs/results.md, "
                        "\"Where the KGD's pressure excess came from\"), and the LEFM-equivalent half-length maps the "
                        "traction-free one through the exact cohesive crack of the same volume (scripts/compare_kgd.py); "
                        "p(0) is read in the fluid cells around the source (fluid/wellbore_pressure.hpp).",
    "kgd_reference_lubrication": "The same with configs/kgd_verification_lubrication.toml: the fluid swapped for "
                                 "hydrofrac-lubrication, on the LB scene's earlier solid (nodal insertion, a 10x pseudo-density, "
                                 "a 1 m square; docs/lubrication.md). Below 1 mm its "
                                 "explicit coupling does not hold (the pressure climbs as the relaxed loads trail it: the "
                                 "0.667 and 0.5 mm rows); the scene ships at 1 mm.",
    "reference_pair_serial-explicit_r0.5": "Three processes, the reference pair (docs/reference-problem.md) at "
                                           "r = K C / V0 = 0.5 under the paper's serial explicit scheme: the loads "
                                           "lag one window, a first-order error in the window.",
    "reference_pair_serial-implicit_r0.5": "The same pair under serial-implicit IQN-ILS (limits 1e-8): the "
                                           "error is the implicit step's (first order in the window), at 3-4 "
                                           "exchanges per window.",
    "reference_pair_serial-implicit_r1000": "r = 1000, where no explicit scheme runs (stopped as unstable, "
                                            "docs/coupling.md): serial-implicit IQN-ILS.",
}


def write_report(rows, doc, figure, failures=()):
    by_rung = {}
    for r in rows:
        by_rung.setdefault(r["rung"], []).append(r)
    lines = [
        "# Error against run time",
        "",
        "Generated by `scripts/study.sh` (build, then `scripts/study.py`) from runs on this machine; do not",
        "edit by hand. Each rung of the verification ladder (DESIGN §8) at four or more resolutions: the",
        "error against the analytic solution, the wall-clock time (in-process rungs: the solve; coupled",
        "rungs: the coupler's whole run, with the solid's and fluid's compute time and the coupler's",
        "communication time from the result file), and the observed order in the resolution and",
        "against run time beside the expected order.",
        "",
        "![error against run time](figures/error_vs_runtime.png)",
        "",
    ]
    for rung, rs in by_rung.items():
        lines += ["## " + rung, "", NOTES.get(rung, ""), "", "Error: " + rs[0]["error_name"] +
                  ". Expected order in the resolution: %g." % rs[0]["expected_order"], ""]
        extra_keys = list(dict.fromkeys(k for r in rs for k in r["extra"]))
        head = [rs[0]["resolution_name"], "error", "wall [s]", "observed order", "error vs run-time slope"] + extra_keys
        lines.append("| " + " | ".join(head) + " |")
        lines.append("|" + "---:|" * len(head))
        for r, (order, slope) in zip(rs, observed_orders(rs)):
            res = r.get("resolution_label", "%g" % r["resolution"])
            cells = [res, "%.3e" % r["error"], "%.4g" % r["wall_s"], order, slope]
            cells += ["%.4g" % r["extra"][k] if k in r["extra"] else "" for k in extra_keys]
            lines.append("| " + " | ".join(cells) + " |")
        lines.append("")
    if failures:
        lines += ["## Runs that failed", ""]
        for rung, message in failures:
            detail = [m for m in message.splitlines() if "error" in m.lower()] or message.splitlines()[:1]
            lines += ["* **%s**: %s" % (rung, detail[-1].strip() if detail else "?"), ""]
    with open(doc, "w") as f:
        f.write("\n".join(lines))

    fig, ax = plt.subplots(figsize=(7.5, 5.5))
    for rung, rs in by_rung.items():
        ts = [max(r["wall_s"], 1e-6) for r in rs]
        es = [r["error"] for r in rs]
        ax.loglog(ts, es, "o-", label=rung)
    ax.set_xlabel("wall-clock time [s]")
    ax.set_ylabel("relative error")
    ax.set_title("hydrofrac verification ladder: error against run time")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(figure, dpi=110)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--rungs", default="", help="comma-separated subset of: " + ", ".join(RUNGS))
    ap.add_argument("--doc", default=os.path.join(ROOT, "docs", "error-vs-runtime.md"))
    ap.add_argument("--figure", default=os.path.join(ROOT, "docs", "figures", "error_vs_runtime.png"))
    ap.add_argument("--update", action="store_true",
                    help="keep the other rungs' rows of the last run (build/study/rows.json) and redo only --rungs")
    args = ap.parse_args()
    chosen = [r for r in args.rungs.split(",") if r] or list(RUNGS)
    unknown = [r for r in chosen if r not in RUNGS]
    if unknown:
        raise SystemExit("unknown rung(s) %s; choose from %s" % (", ".join(unknown), ", ".join(RUNGS)))
    rows, failures = [], []
    for rung in chosen:
        # A rung whose run fails is reported in the document (with the run's own message) and
        # makes the exit status 1; the other rungs still run.
        try:
            new = in_process_rungs([]) if RUNGS[rung] is None else RUNGS[rung]()
        except SystemExit as e:
            log("rung %s failed: %s" % (rung, str(e).splitlines()[0] if str(e) else "?"))
            failures.append((rung, str(e)))
            continue
        rows += [dict(r, group=rung) for r in new]
    for r in rows:
        log("%-26s %-8s error %.3e  %.3g s" % (r["rung"], r.get("resolution_label", "%g" % r["resolution"]),
                                              r["error"], r["wall_s"]))
    saved = os.path.join(WORK, "rows.json")
    if args.update and os.path.exists(saved):
        with open(saved) as f:
            kept = [r for r in json.load(f) if r.get("group") not in chosen]
        rows = kept + rows
    os.makedirs(WORK, exist_ok=True)
    with open(saved, "w") as f:
        json.dump(rows, f)
    os.makedirs(os.path.dirname(args.figure), exist_ok=True)
    write_report(rows, args.doc, args.figure, failures)
    log("wrote %s and %s" % (args.doc, args.figure))
    if failures:
        raise SystemExit("study: %d rung(s) failed: %s" % (len(failures), ", ".join(r for r, _ in failures)))


if __name__ == "__main__":
    main()
