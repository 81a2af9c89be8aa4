#!/usr/bin/env python3
"""Benchmark of the two fluids on the same solid (docs/lubrication.md, "Benchmark"): each LB
scene and its lubrication twin (configs/*_lubrication.toml) run one after the other with all
three processes; per process the compute seconds per simulated second, the solid's share of
the compute, and the largest mass-balance error. Scenes: kgd_verification at 1 mm for 0.3 s and
discontinuity_weak for 2.2 s (shortened so that a pair runs in a few minutes).
Usage: scripts/bench_fluids.py (after a build; prints a Markdown table)."""

import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from scene_edit import edit, read_result, run_scene  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
WORK = os.path.join(ROOT, "build", "bench-fluids")

SCENES = [
    # (label, LB scene, its lubrication twin, edits for both)
    ("kgd_verification, 1 mm, 0.3 s", "kgd_verification", "kgd_verification_lubrication",
     {"run.end_time_s": 0.3, "run.fields": False, "solid.mesh.fine_size_m": 0.001}),
    ("discontinuity_weak, 2.2 s", "discontinuity_weak", "discontinuity_weak_lubrication",
     {"run.end_time_s": 2.2, "run.fields": False}),
]


def measure(scene, changes, name):
    text = edit(open(os.path.join(ROOT, "configs", scene + ".toml")).read(), changes)
    code, wall, out, result = run_scene(ROOT, text, name, WORK, 1800)
    history, attrs = read_result(result)
    if code != 0 or history is None:
        raise SystemExit(f"bench_fluids: {scene} failed:\n{out[-2000:]}")
    simulated = float(history["time_s"][-1])
    solid = float(history["solid/compute_s"].sum())
    fluid = float(history["fluid/compute_s"].sum())
    error = np.abs(history["fluid/mass_balance_error_m2"]) / np.maximum(history["fluid/fracture_volume_m2"], 1e-300)
    return {"wall_s": wall, "simulated_s": simulated, "solid_per_s": solid / simulated, "fluid_per_s": fluid / simulated,
            "solid_share": solid / (solid + fluid), "mass": float(error.max())}


def main():
    print("| scene | fluid | wall time (s) | solid compute per simulated s | fluid compute per simulated s | "
          "solid's share | fluid: LB / lubrication | largest mass error / V |")
    print("|---|---|---|---|---|---|---|---|")
    for label, lb, lub, changes in SCENES:
        a = measure(lb, changes, lb + "_lb")
        b = measure(lub, changes, lub)
        for fluid_name, r in (("LB", a), ("lubrication", b)):
            ratio = f"{a['fluid_per_s'] / b['fluid_per_s']:.1f}x" if fluid_name == "lubrication" else ""
            print(f"| {label} | {fluid_name} | {r['wall_s']:.1f} | {r['solid_per_s']:.1f} s | {r['fluid_per_s']:.2f} s | "
                  f"{100 * r['solid_share']:.1f} % | {ratio} | {r['mass']:.1e} |", flush=True)


if __name__ == "__main__":
    main()
