#!/usr/bin/env python3
"""The fluid's mass balance over every shipped coupled scene (docs/fluid.md, "Mass balance"):
each scene of configs/ with a fluid that keeps the balance (the LB, the lubrication fluid) runs
as shipped, without field snapshots, and the table gives per scene the largest |error| over
the windows relative to the fluid volume then (injected = change of the volume the fluid holds
+ stored by compression + error), where it happened, the walls' overlap at junctions relative
to the same volume (the LB: elements covering a cell twice, reported apart), and the wall time.
Usage: scripts/mass_balance.py [--bin DIR] [--only NAME ...] (after a build; prints Markdown)."""

import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from scene_edit import edit, read_result, run_scene  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
WORK = os.path.join(ROOT, "build", "mass-balance")

# Every shipped scene whose fluid reports the balance, gel and rock. kgd.toml (the paper's own
# LB step, invalid) stops by design at its first check and is listed for what it ran.
SCENES = ["kgd_small", "coupled_sneddon", "discontinuity_weak", "discontinuity_strong", "inclusions",
          "kgd_verification", "kgd_rock", "kgd", "discontinuity_weak_lubrication", "kgd_verification_lubrication"]


def measure(scene, bin_dir):
    text = edit(open(os.path.join(ROOT, "configs", scene + ".toml")).read(), {"run.fields": False})
    code, wall, out, result = run_scene(ROOT, text, scene, WORK, 7200, bin_dir)
    history, _ = read_result(result)
    if history is None or "fluid/mass_balance_error_m2" not in history:
        return {"scene": scene, "code": code, "wall_s": wall, "windows": 0, "note": out.strip().splitlines()[-1:]}
    t = history["time_s"]
    error = np.abs(history["fluid/mass_balance_error_m2"])
    volume = history.get("fluid/lattice_volume_m2", history["fluid/fracture_volume_m2"])
    relative = np.where(volume > 0, error / np.maximum(volume, 1e-300), 0.0)
    i = int(np.argmax(relative))
    overlap = history.get("fluid/wall_overlap_m2")
    overlap_rel = float(np.max(np.where(volume > 0, overlap / np.maximum(volume, 1e-300), 0.0))) if overlap is not None else None
    fluid = "lubrication" if scene.endswith("_lubrication") else "LB"
    return {"scene": scene, "fluid": fluid, "code": code, "wall_s": wall, "windows": len(t), "t_end": float(t[-1]),
            "largest": float(relative[i]), "at": float(t[i]), "overlap": overlap_rel,
            "note": "" if code == 0 else out.strip().splitlines()[-1]}


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--bin", help="directory of the hydrofrac executables (default build/bin)")
    parser.add_argument("--only", nargs="*", help="scene names to run (default: all of SCENES)")
    args = parser.parse_args()
    print("| scene | fluid | windows (to t) | largest \\|error\\| / fluid volume | at t [s] | walls' overlap / fluid volume | wall time [s] | exit |")
    print("|---|---|---|---|---|---|---|---|")
    for scene in args.only or SCENES:
        r = measure(scene, args.bin)
        if not r["windows"]:
            print(f"| {scene} | | 0 | | | | {r['wall_s']:.0f} | {r['code']}: {r['note']} |", flush=True)
            continue
        overlap = "" if r["overlap"] is None else f"{r['overlap']:.1e}"
        exit_note = f"{r['code']}" + (f": {r['note']}" if r["note"] else "")
        print(f"| {scene} | {r['fluid']} | {r['windows']} (to {r['t_end']:.4g} s) | {r['largest']:.1e} | {r['at']:.4g} | "
              f"{overlap} | {r['wall_s']:.0f} | {exit_note} |", flush=True)


if __name__ == "__main__":
    main()
