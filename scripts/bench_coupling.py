#!/usr/bin/env python3
"""Benchmark of the coupling schemes (docs/coupling.md, "Benchmark"): iterations and wall time
per window of each acceleration on the reference pair at r = 10 and 1000 (three processes over
loopback TCP), and on the rock-and-water KGD (configs/kgd_rock.toml, first 0.2 ms); and the
parallel-implicit scheme's wall time per window against the serial one, where the solid and
the fluid then compute at the same time on separate cores.
Usage: scripts/bench_coupling.py (after a build; prints a Markdown table)."""

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from scene_edit import edit, read_result, run_scene  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
WORK = os.path.join(ROOT, "build", "bench-coupling")


def run(text, name, timeout_s=900):
    code, wall, out, result = run_scene(ROOT, text, name, WORK, timeout_s)
    history, attrs = read_result(result)
    if code != 0 or history is None:
        return None
    windows = len(history["step"])
    return {
        "iterations": float(history["coupler/iterations"].mean()) if "coupler/iterations" in history else 1.0,
        "ms_per_window": 1e3 * attrs["wall_s"] / windows,
        "solid_ms": 1e3 * float(history["solid/compute_s"].sum()) / windows,
        "fluid_ms": 1e3 * float(history["fluid/compute_s"].sum()) / windows,
        "windows": windows,
    }


def reference(scheme, acceleration, r, omega):
    base = open(os.path.join(ROOT, "configs", "reference_slot.toml")).read()
    k = r * 1.0e-3 / 5.0e-10  # r = K C / V0 with the scene's slot
    text = edit(base, {"run.dt_s": 5e-3, "run.end_time_s": 0.5, "run.fields": False, "coupling.scheme": scheme,
                       "coupling.acceleration": acceleration, "coupling.initial_relaxation": omega,
                       "coupling.max_iterations": 400, "coupling.walls_limit": 1e-6, "coupling.loads_limit": 1e-6,
                       "coupling.substeps": 1, "solid.relaxation": 1.0, "fluid.bulk_modulus_pa": k})
    return run(text, "reference_%s_%s_r%g" % (scheme, acceleration, r))


def rock(scheme):
    text = open(os.path.join(ROOT, "configs", "kgd_rock.toml")).read()
    text = edit(text, {"run.end_time_s": 2.0e-4, "run.fields": False, "coupling.scheme": scheme})
    return run(text, "rock_%s" % scheme)


def main():
    rows = []
    for r in (10, 1000):
        for scheme in ("serial-implicit", "parallel-implicit"):
            for acceleration, omega in (("constant", 1.5 / (1 + r)), ("aitken", 0.1), ("iqn-ils", 0.1)):
                if scheme == "parallel-implicit" and acceleration == "aitken":
                    continue  # refused: the Jacobi map's eigenvalues are complex (docs/coupling.md)
                rows.append(("reference pair, r = %g" % r, scheme, acceleration, reference(scheme, acceleration, r, omega)))
    for scheme in ("serial-implicit", "parallel-implicit"):
        rows.append(("kgd_rock, 0.2 ms", scheme, "iqn-ils", rock(scheme)))
    print("| case | scheme | acceleration | iterations / window | wall ms / window | solid ms / window | fluid ms / window |")
    print("|---|---|---|---:|---:|---:|---:|")
    for case, scheme, acceleration, m in rows:
        if m is None:
            print("| %s | %s | %s | failed | | | |" % (case, scheme, acceleration))
        else:
            print("| %s | %s | %s | %.2f | %.3g | %.3g | %.3g |" % (case, scheme, acceleration, m["iterations"],
                                                                  m["ms_per_window"], m["solid_ms"], m["fluid_ms"]))


if __name__ == "__main__":
    main()
