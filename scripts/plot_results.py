#!/usr/bin/env python3
"""Plot a hydrofrac coupled result file: injection pressure, crack length and wellbore opening
against time (with the toughness-regime KGD solution where the scene is a KGD), and the crack
path from the wall snapshots. PNGs go beside the result file unless OUT_DIR is given.

Usage: plot_results.py RESULT.h5 [OUT_DIR]

The KGD curves (PHYSICS.md §4, toughness regime, zero viscosity) are drawn twice:
  * against the volume actually in the crack, l = (E' V / (2 sqrt(pi) K_Ic))^(2/3), which
    tests the fracture mechanics whatever the LB stores by compression;
  * against Q0 t, which also needs the mass balance of an incompressible fluid.
V is the fluid region's area as the fluid reports it (fluid/fracture_volume_m2).
"""
import math
import os
import sys
import tomllib

import h5py
import numpy as np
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


def toughness_half_length(volume_m2, e_prime, k_ic):
    """Toughness-regime KGD half-length for the fracture volume V (PHYSICS §4)."""
    return (e_prime * volume_m2 / (2 * math.sqrt(math.pi) * k_ic)) ** (2 / 3)


def save(fig, out_dir, name, dpi):
    path = os.path.join(out_dir, name)
    fig.savefig(path, dpi=dpi)
    plt.close(fig)
    return path


def draw_mesh(ax, solid_path, materials):
    """The last solid snapshot's triangles, displaced, coloured by material."""
    import matplotlib.tri as mtri
    with h5py.File(solid_path, "r") as sf:
        mesh_names = sorted(sf["mesh"], key=int)
        mesh = sf["mesh"][mesh_names[-1]]
        last = sf["fields"][sorted(sf["fields"])[-1]]
        xy = mesh["xy"][:]
        u = last["displacement"][:]
        if len(u) != len(xy):  # the last field snapshot belongs to an older mesh
            u = np.zeros_like(xy)
        tri = mtri.Triangulation(xy[:, 0] + u[:, 0], xy[:, 1] + u[:, 1], mesh["triangles"][:])
        material = mesh["material"][:]
    cmap = plt.get_cmap("Pastel1", max(len(materials), 1))
    ax.tripcolor(tri, facecolors=material, cmap=cmap, vmin=-0.5, vmax=max(len(materials), 1) - 0.5, edgecolors="0.75",
                 linewidth=0.1)
    for k, name in enumerate(materials):
        ax.fill([], [], color=cmap(k), label=name)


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
        if "solid" not in h or "crack_length_m" not in h["solid"]:
            print("hydrofrac: plot_results needs a run with the FEM solid; use plot_history.py", file=sys.stderr)
            return 1
        coupled = "fluid" in h and "injection_pressure_pa" in h["fluid"]
        # Tip-to-tip span when the solid reports it (crack_length_m also sums branches and
        # closed elements); for a KGD along the notch that is twice the half-length.
        length = h["solid/crack_span_m"][:] if "crack_span_m" in h["solid"] else h["solid/crack_length_m"][:]
        opening = h["solid/wellbore_opening_m"][:]
        p_wall = h["solid/crack_pressure_pa"][:]
        p_inj = h["fluid/injection_pressure_pa"][:] if coupled else None
        kgd = kgd_constants(scene) if coupled else None
        if kgd and "fracture_volume_m2" not in h["fluid"]:
            print("hydrofrac: this file has no fluid/fracture_volume_m2 (an older run): no KGD curves", file=sys.stderr)
            kgd = None

        # 1. Pressure against time.
        fig, ax = plt.subplots(figsize=(7, 3.5))
        if coupled:
            ax.plot(t, p_inj, lw=1, label="injection cells (fluid)")
        ax.plot(t, p_wall, lw=1, ls="--" if coupled else "-", label="mean on the crack faces (solid)")
        if kgd:
            e_prime, k_ic, _ = kgd
            half = [l / 2 for l in length]
            ax.plot(t, [k_ic / math.sqrt(math.pi * a) for a in half], lw=1, color="k", alpha=0.6,
                    label=r"LEFM $K_{Ic}/\sqrt{\pi l}$ at the current length")
        ax.set_xlabel("time [s]")
        ax.set_ylabel("pressure [Pa]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
        ax.set_title(f"{stem}: {'injection' if coupled else 'crack'} pressure (run {status})")
        fig.tight_layout()
        written.append(save(fig, out_dir, f"{stem}_pressure.png", 110))

        # 2. Crack half-length and wellbore opening, with the toughness solution.
        fig, (a1, a2) = plt.subplots(2, 1, figsize=(7, 5.5), sharex=True)
        a1.plot(t, length / 2, lw=1.2, label="simulation (half-length)")
        a2.plot(t, opening * 1e3, lw=1.2, label="simulation")
        if kgd:
            e_prime, k_ic, q0 = kgd
            v = h["fluid/fracture_volume_m2"][:]  # the fluid region's exact area
            l_v = [toughness_half_length(vi, e_prime, k_ic) for vi in v]
            w_v = [4 * (k_ic / math.sqrt(math.pi * l)) * l / e_prime for l in l_v]  # w0 = 4 p l / E'
            # The same, if all injected fluid went into the crack.
            l_q = [toughness_half_length(v[0] + q0 * ti, e_prime, k_ic) for ti in t]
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
        written.append(save(fig, out_dir, f"{stem}_growth.png", 110))

        # 3. The crack path over the mesh coloured by material (from the solid's field file when
        #    it wrote one), with the crack faces of the last wall snapshot.
        walls = f.get("fields/walls")
        solid_fields = f.attrs.get("solid_fields")
        if walls is not None and len(walls):
            names = sorted(walls)
            last_walls = walls[names[-1]]
            fig, ax = plt.subplots(figsize=(8, 6))
            materials = [m["name"] for m in scene.get("solid", {}).get("material", [])]
            if solid_fields and os.path.exists(os.path.join(os.path.dirname(os.path.abspath(path)), os.path.basename(solid_fields))):
                draw_mesh(ax, os.path.join(os.path.dirname(os.path.abspath(path)), os.path.basename(solid_fields)), materials)
            xy, seg = last_walls["xy"][:], last_walls["segments"][:].astype(int)
            wet = last_walls["wetted"][:]
            for s_, (a, b) in enumerate(seg):
                colour = "tab:blue" if wet[s_] or not coupled else "tab:red"
                ax.plot([xy[a, 0], xy[b, 0]], [xy[a, 1], xy[b, 1]], color=colour, lw=1.2)
            ax.plot([], [], color="tab:blue", label="crack face, wetted" if coupled else "crack face")
            if coupled:
                ax.plot([], [], color="tab:red", label="crack face, dry")
            pad = 0.3 * max(np.ptp(xy[:, 0]), np.ptp(xy[:, 1]), 1e-9)
            ax.set_xlim(xy[:, 0].min() - pad, xy[:, 0].max() + pad)
            ax.set_ylim(xy[:, 1].min() - pad, xy[:, 1].max() + pad)
            ax.set_aspect("equal")
            ax.set_xlabel("x [m]")
            ax.set_ylabel("y [m]")
            ax.legend(fontsize=8, loc="upper right")
            ax.set_title(f"{stem}: crack at t = {last_walls.attrs['time_s']:.3g} s (displaced) over the mesh")
            fig.tight_layout()
            written.append(save(fig, out_dir, f"{stem}_crack_path.png", 130))
    for png in written:
        print(f"hydrofrac: plot {png}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
