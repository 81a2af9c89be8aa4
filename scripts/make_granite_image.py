#!/usr/bin/env python3
"""Make configs/granite_minerals.png: a synthetic granite grain map (the paper's photograph is
not available). A Voronoi tessellation of random seeds (fixed RNG seed, so the file is
reproducible) on a 64 x 64 pixel grid; each grain is quartz, feldspar or biotite with
probabilities 0.35 / 0.50 / 0.15 (a typical granite's modal composition). Colours:
quartz #e0e0e0, feldspar #d08080, biotite #202020 (configs/granite.toml maps them).

Usage: make_granite_image.py [OUT.png]
"""
import random
import struct
import sys
import zlib

SIZE = 64
GRAINS = 70
COLOURS = {"quartz": (0xE0, 0xE0, 0xE0), "feldspar": (0xD0, 0x80, 0x80), "biotite": (0x20, 0x20, 0x20)}


def png(path, pixels):
    """A plain 8-bit RGB PNG (no dependencies)."""
    raw = b"".join(b"\x00" + bytes(c for px in row for c in px) for row in pixels)

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n")
        f.write(chunk(b"IHDR", struct.pack(">IIBBBBB", SIZE, SIZE, 8, 2, 0, 0, 0)))
        f.write(chunk(b"IDAT", zlib.compress(raw, 9)))
        f.write(chunk(b"IEND", b""))


def main() -> int:
    out = sys.argv[1] if len(sys.argv) > 1 else "configs/granite_minerals.png"
    rng = random.Random(54)  # the paper's section number: any fixed seed
    seeds = [(rng.uniform(0, SIZE), rng.uniform(0, SIZE)) for _ in range(GRAINS)]
    kinds = [rng.choices(list(COLOURS), weights=[0.35, 0.50, 0.15])[0] for _ in range(GRAINS)]
    pixels = []
    for y in range(SIZE):
        row = []
        for x in range(SIZE):
            nearest = min(range(GRAINS), key=lambda k: (seeds[k][0] - x - 0.5) ** 2 + (seeds[k][1] - y - 0.5) ** 2)
            row.append(COLOURS[kinds[nearest]])
        pixels.append(row)
    png(out, pixels)
    counts = {k: sum(row.count(c) for row in pixels) / SIZE**2 for k, c in COLOURS.items()}
    print(f"hydrofrac: wrote {out}: " + ", ".join(f"{k} {v:.0%}" for k, v in counts.items()))
    return 0


if __name__ == "__main__":
    sys.exit(main())
