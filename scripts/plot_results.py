#!/usr/bin/env python3
"""Plot a hydrofrac coupled result file: injection pressure, crack length and wellbore opening
against time (with the toughness-regime KGD solution where the scene is a KGD), and the crack
path from the wall snapshots. PNGs go beside the result file unless OUT_DIR is given.

Usage: plot_results.py RESULT.h5 [OUT_DIR]

The KGD curves (PHYSICS.md §4, toughness regime, zero viscosity) are drawn twice:
  * against the volume actually in the crack, l = (E' V / (2 sqrt(pi) K_Ic))^(2/3), which
    tests the fracture mechanics whatever the LB stores by compression;
  * against Q0 t, which also needs the mass balance of an incompressible fluid.
V is the notch's initial volume (elliptic, from the first wellbore opening) plus the
fracture volume change the fluid reports.
"""
import math
import os
import sys
import tomllib

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def kgd_constants(scene):
    """E' and K_Ic of the first material / fracture law, or None if the scene is not a KGD."""
    solid = scene.get("solid", {})
    fluid = scene.get("fluid", {})
    if not solid.get("material") or not solid.get("fracture") or "injection_rate_m2_per_s" not in fluid:
        return None
    mat, frac = solid["material"][0], solid["fracture"][0]
    e, nu = mat["youngs_modulus_pa"], mat["poisson_ratio"]
    e_prime = e / (1 - nu * nu) if solid.get("plane", "strain") == "strain" else e
    k_ic = math.sqrt(e_prime * frac["phi_n_j_per_m2"])
    return e_prime, k_ic, fluid["injection_rate_m2_per_s"]


def main() -> int:
    if len(sys.argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    path = sys.argv[1]
    out_dir = sys.argv[2] if len(sys.argv) > 2 else os.path.dirname(os.path.abspath(path))
    stem = os.path.splitext(os.path.basename(path))[0]
    written = []
    with h5py.File(path, "r") as f:
        scene_text = f["scene"][()]
        scene = tomllib.loads(scene_text.decode() if isinstance(scene_text, bytes) else scene_text)
        h = f["history"]
        t = h["time_s"][:]
        status = f.attrs.get("status", "?")
        if "solid" not in h or "fluid" not in h:
            print("hydrofrac: plot_results needs a run with a solid and a fluid; use plot_history.py", file=sys.stderr)
            return 1
        length = h["solid/crack_length_m"][:]
        opening = h["solid/wellbore_opening_m"][:]
        p_inj = h["fluid/injection_pressure_pa"][:]
        p_wall = h["solid/crack_pressure_pa"][:]
        dv = h["fluid/fracture_volume_change_m2"][:]
        kgd = kgd_constants(scene)

        # 1. Pressure against time.
        fig, ax = plt.subplots(figsize=(7, 3.5))
        ax.plot(t, p_inj, lw=1, label="injection cells (fluid)")
        ax.plot(t, p_wall, lw=1, ls="--", label="mean on the crack faces (solid)")
        if kgd:
            e_prime, k_ic, _ = kgd
            half = [l / 2 for l in length]
            ax.plot(t, [k_ic / math.sqrt(math.pi * a) for a in half], lw=1, color="k", alpha=0.6,
                    label=r"LEFM $K_{Ic}/\sqrt{\pi l}$ at the current length")
        ax.set_xlabel("time [s]")
        ax.set_ylabel("pressure [Pa]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
        ax.set_title(f"{stem}: injection pressure (run {status})")
        fig.tight_layout()
        written.append(os.path.join(out_dir, f"{stem}_pressure.png"))
        fig.savefig(written[-1], dpi=110)
        plt.close(fig)

        # 2. Crack half-length and wellbore opening, with the toughness solution.
        fig, (a1, a2) = plt.subplots(2, 1, figsize=(7, 5.5), sharex=True)
        a1.plot(t, length / 2, lw=1.2, label="simulation (half-length)")
        a2.plot(t, opening * 1e3, lw=1.2, label="simulation")
        if kgd:
            e_prime, k_ic, q0 = kgd
            v0 = math.pi * opening[0] * (length[0] / 2) / 2  # elliptic notch: pi w0 a / 2
            v = [v0 + d for d in dv]
            l_v = [(e_prime * vi / (2 * math.sqrt(math.pi) * k_ic)) ** (2 / 3) for vi in v]
            w_v = [4 * (k_ic / math.sqrt(math.pi * l)) * l / e_prime for l in l_v]
            vq = [v0 + q0 * ti for ti in t]  # the same, if all injected fluid went into the crack
            l_q = [(e_prime * vi / (2 * math.sqrt(math.pi) * k_ic)) ** (2 / 3) for vi in vq]
            a1.plot(t, l_v, "k--", lw=1, label="toughness KGD at the crack's volume V(t)")
            a1.plot(t, l_q, "k:", lw=1, label=r"toughness KGD at $V_0 + Q_0 t$")
            a2.plot(t, [w * 1e3 for w in w_v], "k--", lw=1, label="toughness KGD at V(t)")
        a1.set_ylabel("half-length l [m]")
        a2.set_ylabel("wellbore opening [mm]")
        a2.set_xlabel("time [s]")
        for ax in (a1, a2):
            ax.grid(alpha=0.3)
            ax.legend(fontsize=8)
        a1.set_title(f"{stem}: crack growth")
        fig.tight_layout()
        written.append(os.path.join(out_dir, f"{stem}_growth.png"))
        fig.savefig(written[-1], dpi=110)
        plt.close(fig)

        # 3. The crack path: the last wall snapshot, faces coloured by wetted, earlier ones grey.
        walls = f.get("fields/walls")
        if walls is not None and len(walls):
            names = sorted(walls)
            fig, ax = plt.subplots(figsize=(8, 3))
            for k, name in enumerate(names):
                g = walls[name]
                xy, seg = g["xy"][:], g["segments"][:].astype(int)
                last = k == len(names) - 1
                wet = g["wetted"][:]
                for s, (a, b) in enumerate(seg):
                    colour = ("tab:blue" if wet[s] else "tab:red") if last else "0.8"
                    ax.plot([xy[a, 0], xy[b, 0]], [xy[a, 1], xy[b, 1]], color=colour, lw=1.2 if last else 0.6)
            ax.plot([], [], color="tab:blue", label="wetted face (last snapshot)")
            ax.plot([], [], color="tab:red", label="dry face")
            ax.plot([], [], color="0.8", label="earlier snapshots")
            ax.set_aspect("equal", adjustable="datalim")
            ax.set_xlabel("x [m]")
            ax.set_ylabel("y [m]")
            ax.legend(fontsize=8, loc="upper right")
            ax.set_title(f"{stem}: crack faces at t = {walls[names[-1]].attrs['time_s']:.3g} s (displaced)")
            fig.tight_layout()
            written.append(os.path.join(out_dir, f"{stem}_crack_path.png"))
            fig.savefig(written[-1], dpi=110)
            plt.close(fig)
    for png in written:
        print(f"hydrofrac: plot {png}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
