#!/usr/bin/env python3
"""The stability matrix (issue 6): scenes that push each solver and the coupling to its limits,
each run as real processes. A case either stays stable (no NaN, bounded solid kinetic energy,
mass balance within its bound) or stops early with a diagnostic that names the quantity out of
range; anything else (a silent blow-up, a hang) is a failure of the code and is reported as such.
Writes docs/stability.md. Usage: scripts/stability_matrix.py [--cases id,...]
(normally through scripts/study.sh)."""

import argparse
import math
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from scene_edit import edit, read_result, remove_section, run_scene  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
WORK = os.path.join(ROOT, "build", "stability")
MASS_BOUND = 0.10  # |mass balance error| / injected volume; the KGD test holds 3 % at dx 0.4 mm


def scene(name):
    return open(os.path.join(ROOT, "configs", name + ".toml")).read()


def dry(name, rate_pa_per_s):
    """A coupled scene without its fluid, under a pressure rising at rate_pa_per_s."""
    return edit(remove_section(scene(name), "fluid"), {"solid.loading.pressure_rate_pa_per_s": rate_pa_per_s})


# (id, group, what is pushed, scene text, run-time limit [s])
def cases():
    granite_fine = edit(scene("granite"), {"run.end_time_s": 2.0e-4, "solid.mesh.element_size_m": 2.5e-4,
                                            "run.output_interval_s": 1e-4})
    yield ("granite_fine_mesh", "stiff", "granite moduli (80 GPa) on a mesh of half the element size, "
           "n_sc of the scene (1200)", granite_fine, 300)
    yield ("granite_fine_mesh_enough_substeps", "stiff", "the same with n_sc = 2600",
           edit(granite_fine, {"coupling.substeps": 2600}), 300)
    yield ("stiff_contact_penalty", "stiff", "notch_growth with a contact penalty of 1e16 Pa/m",
           edit(scene("notch_growth"), {"solid.contact_stiffness_pa_per_m": 1.0e16}), 120)
    incl = edit(dry("inclusions", 4000.0), {"run.end_time_s": 0.2, "run.output_interval_s": 0.1})
    yield ("inclusion_contrast_10", "stiff", "inclusions 10x stiffer than the matrix (the scene), dry, 4 kPa/s",
           incl, 300)
    incl100 = edit(incl, {"solid.material#1.youngs_modulus_pa": 9.6e6})
    yield ("inclusion_contrast_100", "stiff", "inclusions 100x stiffer, n_sc of the scene (16)", incl100, 300)
    yield ("inclusion_contrast_100_enough_substeps", "stiff", "inclusions 100x stiffer, n_sc = 60",
           edit(incl100, {"coupling.substeps": 60}), 300)
    slot = scene("slot_injection")
    yield ("tau_near_one_half", "extreme", "fluid only: BGK at tau* = 0.5003 (nu = 1e-9 m^2/s), "
           "injection 2e-7 m^2/s (200x the scene)",
           edit(slot, {"fluid.viscosity_m2_per_s": 1.0e-9, "fluid.injection_rate_m2_per_s": 2.0e-7}), 120)
    yield ("tau_near_one_half_with_flow", "extreme", "fluid only: tau* = 0.5003 with injection 2e-6 m^2/s "
           "(Mach 0.06 at tau* = 0.8)",
           edit(slot, {"fluid.viscosity_m2_per_s": 1.0e-9, "fluid.injection_rate_m2_per_s": 2.0e-6}), 120)
    yield ("mach_below_limit", "extreme", "fluid only: injection 7e-6 m^2/s into the slot (7000x the scene)",
           edit(slot, {"fluid.injection_rate_m2_per_s": 7.0e-6}), 120)
    yield ("mach_near_limit", "extreme", "fluid only: injection 1e-5 m^2/s into the slot (1e4 x the scene)",
           edit(slot, {"fluid.injection_rate_m2_per_s": 1.0e-5}), 120)
    yield ("compressibility_far_above_1", "extreme", "fluid only: dt 10x the scene (K 100x lower), injection "
           "1e-7 m^2/s for 8 s: p_max / K >> 1",
           edit(slot, {"run.dt_s": 4.0e-4, "run.end_time_s": 8.0, "fluid.injection_rate_m2_per_s": 1.0e-7}), 120)
    kgd = edit(scene("kgd_small"), {"run.end_time_s": 0.5, "run.output_interval_s": 0.25, "run.fields": False})
    yield ("very_large_q", "extreme", "kgd_small with Q = 6e-2 m^2/s (100x)",
           edit(kgd, {"fluid.injection_rate_m2_per_s": 6.0e-2}), 300)
    yield ("very_small_fracture_energy", "extreme", "kgd_small with phi = 0.01 J/m^2 (1/1000)",
           edit(kgd, {"solid.fracture#0.phi_n_j_per_m2": 0.01}), 300)
    yield ("one_cell_across", "extreme", "kgd_small with LB dx = 4 mm (about one cell across the opening)",
           edit(kgd, {"fluid.dx_m": 4.0e-3, "fluid.injection_radius_m": 4.0e-3}), 300)
    yield ("explicit_coupling_stiff_fluid", "coupling", "kgd_small with dt / 10 = 2.5e-5 s (K = 85 kPa, "
           "100x the scene's) under the plain serial-explicit scheme", edit(kgd, {"run.dt_s": 2.5e-5, "run.end_time_s": 0.2,
                                                      "coupling.substeps": 1}), 300)


def first_diagnostic(log):
    """The coupler's closing error line, else the first error or warning a process printed."""
    lines = [l.strip() for l in log.splitlines() if l.strip()]
    for l in lines:
        if l.startswith("hydrofrac-coupler: error:"):
            return l[len("hydrofrac-coupler: error:"):].strip()
    for key in ("error", "warning"):
        for l in lines:
            if key in l:
                return l
    return ""


def assess(history, attrs):
    """(stable?, what was checked) for a run that completed."""
    notes, ok = [], True
    bad = [k for k, v in history.items() if np.issubdtype(np.asarray(v).dtype, np.number) and not np.all(np.isfinite(v))]
    if bad:
        ok = False
        notes.append("non-finite in " + ", ".join(bad[:3]))
    ke = history.get("solid/kinetic_energy_j_per_m")
    if ke is not None and len(ke) >= 8:
        q = len(ke) // 4
        early, late = float(np.max(ke[: len(ke) - q])), float(np.max(ke[len(ke) - q:]))
        grows = late > 10 * max(early, 1e-300)
        notes.append("solid kinetic energy max %.3g J/m (last quarter %.3g)" % (max(early, late), late))
        if grows:
            ok = False
            notes.append("kinetic energy grows late")
    inj = history.get("fluid/injected_m2")
    err = history.get("fluid/mass_balance_error_m2")
    if inj is not None and err is not None and inj[-1] > 0:
        rel = abs(err[-1]) / inj[-1]
        notes.append("mass balance error %.1f %% of injected" % (100 * rel))
        if rel > MASS_BOUND:
            ok = False
            notes.append("above the %d %% bound" % (100 * MASS_BOUND))
    if "fluid/max_mach" in history:
        notes.append("max Mach %.3g" % float(np.max(history["fluid/max_mach"])))
    if "fluid/compressibility_ratio" in history:
        notes.append("max p/K %.3g" % float(np.max(history["fluid/compressibility_ratio"])))
    if attrs.get("unconverged_windows", 0):
        notes.append("%d unconverged windows" % attrs["unconverged_windows"])
    return ok, "; ".join(notes)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--cases", default="")
    ap.add_argument("--doc", default=os.path.join(ROOT, "docs", "stability.md"))
    args = ap.parse_args()
    wanted = [c for c in args.cases.split(",") if c]
    rows = []
    for cid, group, what, text, limit in cases():
        if wanted and cid not in wanted:
            continue
        print("[stability] %s: %s" % (cid, what), flush=True)
        code, wall, log, result = run_scene(ROOT, text, cid, WORK, limit)
        history, attrs = read_result(result)
        warning = next((l.strip() for l in log.splitlines() if "warning" in l), "")
        if code is None:
            outcome, detail = "FAILURE: no answer within %d s" % limit, ""
        elif code != 0:
            outcome, detail = "stopped with a diagnostic", first_diagnostic(log)
            if not detail:
                outcome = "FAILURE: exit %d without a diagnostic" % code
        elif history is None:
            outcome, detail = "FAILURE: completed without a result file", ""
        else:
            ok, detail = assess(history, attrs)
            outcome = "stable" if ok else "FAILURE: unstable without a diagnostic"
            if warning:
                detail += "; first warning: " + warning
        steps = len(history.get("time_s", [])) if history is not None else 0
        print("[stability]   -> %s (%.1f s, %d windows): %s" % (outcome, wall, steps, detail[:300]), flush=True)
        rows.append((cid, group, what, outcome, detail, wall, steps))
    write_doc(rows, args.doc)
    print("[stability] wrote " + args.doc)
    return 1 if any(r[3].startswith("FAILURE") for r in rows) else 0


# Prose only: the numbers are in the table above, from the runs.
FINDINGS = [
    "* `one_cell_across` ran on without a diagnostic before this matrix existed (measured on the same",
    "  case, 0.5 s): with about one LB cell across the opening the fluid pressure swung between about",
    "  -30 and +40 kPa, the crack faces overlapped, the solid's kinetic energy grew a thousandfold and",
    "  the solid was unconverged in 390 of 500 windows, while the coupler only counted them. Now",
    "  the coupler stops a run in which a solver is unconverged in more than",
    "  `coupling.max_unconverged_share` (0.75) of the last 40 windows, and the fluid warns below 2",
    "  cells across the opening and above 10 % mass-balance error. A hard stop on the mass",
    "  balance was tried and dropped: `configs/coupled_sneddon.toml`, filled from a closed notch,",
    "  carries a 40 % error for most of its run and is otherwise stable.",
    "* `one_cell_across` is stable since the lattice counts partial cells by their fluid fraction",
    "  (2026-12-16, docs/fluid.md): with whole cells switching at each wall step the pressure had",
    "  chattered, and the solid stayed unconverged until the coupler's persistence rule stopped the",
    "  run (31 of 40 windows at t = 0.167 s); now 117 of 500 windows are unconverged, the kinetic",
    "  energy stays bounded and the mass balance closes. The fluid still warns that the flow across",
    "  the opening is not resolved; the persistence stop is tested on a solid asked for more than",
    "  its sub-steps can give (`StabilityGuards.ASolidThatStaysUnconvergedStops…`).",
    "* `inclusion_contrast_100`: the intact mesh passed the DR step check at configure, and the first",
    "  cohesive element next to the stiff inclusion lowered the stable step below dt / n_sc. The solid",
    "  used to name the step only; it now names the sub-step count to use.",
    "* `stiff_contact_penalty`: the stable step is set by the penalty; the message now says so.",
    "* `tau_near_one_half_with_flow`: at tau* = 0.5003 a flow that is steady at Mach 0.06 with",
    "  tau* = 0.8 grows to the Mach limit within 500 steps, with BGK and with TRT alike; the Mach",
    "  guard stops it and now names tau* as the cause. The same tau* with a slow flow stays stable.",
    "* The plain explicit coupling stayed stable with a stiff LB fluid (`explicit_coupling_stiff_fluid`,",
    "  K / p is 1 / (max p/K) in its row): the heavy DR solid is slower than the quasi-static bound of",
    "  docs/reference-problem.md assumes.",
]


def write_doc(rows, path):
    def cell(s):
        return s.replace("|", "\\|").replace("\n", " ")
    lines = [
        "# Stability on stiff and extreme cases",
        "",
        "Generated by `scripts/study.sh` (`scripts/stability_matrix.py`) from runs on this machine; do not",
        "edit by hand. Each case is a scene of `configs/` pushed to a limit and run with the real",
        "processes. Outcome: *stable* (finished; no NaN in the history, the solid's kinetic energy",
        "bounded, fluid mass balance error within %d %% of the injected volume) or *stopped with a" % (100 * MASS_BOUND),
        "diagnostic* (the run ended early, and the first diagnostic names the quantity out of range and",
        "what to change). A FAILURE row is a case the code does not handle and is written down as such.",
        "",
        "| case | group | setting | outcome | first diagnostic / measured | wall [s] | windows |",
        "|---|---|---|---|---|---:|---:|",
    ]
    for cid, group, what, outcome, detail, wall, steps in rows:
        lines.append("| %s | %s | %s | %s | %s | %.1f | %d |" % (cid, group, cell(what), outcome, cell(detail), wall, steps))
    lines += ["", "## What the matrix found, and what changed", ""] + FINDINGS + [""]
    with open(path, "w") as f:
        f.write("\n".join(lines))


if __name__ == "__main__":
    sys.exit(main())
