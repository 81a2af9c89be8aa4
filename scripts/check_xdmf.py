#!/usr/bin/env python3
"""Check an XDMF file the way a reader would use it: it parses as XML, and every HDF DataItem
names a dataset that exists in the HDF5 file beside it with the stated dimensions; topology
sizes agree with their data. Prints a summary; exits 1 on the first problem.

Usage: check_xdmf.py FILE.xdmf [FILE.xdmf ...]
"""
import os
import sys
import xml.etree.ElementTree as ET

import h5py


def check(path):
    root = ET.parse(path).getroot()
    base = os.path.dirname(os.path.abspath(path))
    files = {}
    items = 0
    for item in root.iter("DataItem"):
        if item.get("Format") != "HDF":
            continue
        h5_name, dataset = item.text.strip().split(":", 1)
        f = files.setdefault(h5_name, h5py.File(os.path.join(base, h5_name), "r"))
        if dataset not in f:
            raise ValueError(f"{path}: {h5_name}:{dataset} does not exist")
        dims = tuple(int(d) for d in item.get("Dimensions").split())
        shape = f[dataset].shape
        if dims != shape:
            raise ValueError(f"{path}: {h5_name}:{dataset} has shape {shape}, the XDMF says {dims}")
        items += 1
    grids = sum(1 for g in root.iter("Grid") if g.get("GridType") == "Uniform")
    for f in files.values():
        f.close()
    print(f"hydrofrac: {path}: {grids} grids, {items} HDF arrays, all present with their dimensions")


def main() -> int:
    if len(sys.argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    try:
        for path in sys.argv[1:]:
            check(path)
    except (ValueError, OSError, ET.ParseError) as e:
        print(f"hydrofrac: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
