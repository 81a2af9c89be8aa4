#!/usr/bin/env python3
"""Plot a hydrofrac result file's history: every interface scalar and residual against time.

Usage: plot_history.py RESULT.h5 [OUT_DIR]   (PNGs go beside the result file by default)
"""
import os
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main() -> int:
    if len(sys.argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    path = sys.argv[1]
    out_dir = sys.argv[2] if len(sys.argv) > 2 else os.path.dirname(os.path.abspath(path))
    stem = os.path.splitext(os.path.basename(path))[0]
    with h5py.File(path, "r") as f:
        history = f["history"]
        t = history["time_s"][:]
        status = f.attrs.get("status", "?")
        written = []
        for participant in sorted(k for k in history if isinstance(history[k], h5py.Group)):
            group = history[participant]
            names = [n for n in group if n not in ("substeps",)]
            fig, axes = plt.subplots(len(names), 1, figsize=(7, 1.8 * len(names)), sharex=True, squeeze=False)
            for ax, name in zip(axes[:, 0], names):
                if isinstance(group[name], h5py.Group):
                    # A family of columns (e.g. crack length per fracture law): one axis, a legend.
                    for member in group[name]:
                        ax.plot(t, group[name][member][:], lw=1, label=member)
                    ax.legend(fontsize=6)
                else:
                    y = group[name][:]
                    positive = (y > 0).all() and (name.endswith("residual") or name.endswith("_s"))
                    (ax.semilogy if positive else ax.plot)(t, y, lw=1)
                ax.set_ylabel(name, fontsize=8)
                ax.grid(alpha=0.3)
            axes[-1, 0].set_xlabel("time [s]")
            fig.suptitle(f"{stem}: {participant} (run {status})")
            fig.tight_layout()
            png = os.path.join(out_dir, f"{stem}_{participant}.png")
            fig.savefig(png, dpi=110)
            plt.close(fig)
            written.append(png)
    for png in written:
        print(f"hydrofrac: plot {png}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
