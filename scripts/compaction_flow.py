#!/usr/bin/python3
"""Where the grains of a compaction went, and how porosity varies across the footprint.

    /usr/bin/python3 scripts/compaction_flow.py BEFORE/pack.csv AFTER/pack.csv [--rim 0.5e-3]
        [--slab 2.2e-3 2.8e-3] [--voxel 10e-6] [--columns 5]

- Lateral flow: of the grains whose centres start over the layer's footprint (0.5 mm inside the
  side walls), how many (and how much solid volume) end in the rim, and how many come in from it.
- Column means: voxel porosity of the slab z in [2.2, 2.8] mm in COLUMNS x COLUMNS vertical
  columns over the whole box footprint, and of the rim against the footprint (Janssen's arching
  would make the columns by the walls differ from the centre).
Reads sedrock pack CSVs (docs/file-formats.md); numpy only.
"""
import argparse
import sys

import numpy as np


def read_pack(path):
    box = None
    rows = []
    with open(path) as f:
        for line in f:
            if line.startswith("# box"):
                box = [float(v) for v in line.split()[2:8]]
            elif line.startswith("#") or line.startswith("id"):
                continue
            elif line.strip():
                rows.append([float(v) for v in line.split(",")])
    if box is None:
        sys.exit(f"{path}: no '# box' line")
    a = np.array(rows)
    return {"id": a[:, 0].astype(np.int64), "x": a[:, 1], "y": a[:, 2], "z": a[:, 3], "r": a[:, 4]}, box


def slab_porosity_map(p, box, z0, z1, h):
    nx, ny, nz = (int(round((box[1] - box[0]) / h)), int(round((box[3] - box[2]) / h)), int(round((z1 - z0) / h)))
    solid = np.zeros((nx, ny, nz), dtype=bool)
    xs = box[0] + (np.arange(nx) + 0.5) * h
    ys = box[2] + (np.arange(ny) + 0.5) * h
    zs = z0 + (np.arange(nz) + 0.5) * h
    sel = (p["z"] + p["r"] > z0) & (p["z"] - p["r"] < z1)
    for x, y, z, r in zip(p["x"][sel], p["y"][sel], p["z"][sel], p["r"][sel]):
        i0, i1 = np.searchsorted(xs, x - r), np.searchsorted(xs, x + r)
        j0, j1 = np.searchsorted(ys, y - r), np.searchsorted(ys, y + r)
        k0, k1 = np.searchsorted(zs, z - r), np.searchsorted(zs, z + r)
        if i0 >= i1 or j0 >= j1 or k0 >= k1:
            continue
        d2 = ((xs[i0:i1, None, None] - x) ** 2 + (ys[None, j0:j1, None] - y) ** 2 + (zs[None, None, k0:k1] - z) ** 2)
        solid[i0:i1, j0:j1, k0:k1] |= d2 < r * r
    return solid


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("before")
    ap.add_argument("after")
    ap.add_argument("--rim", type=float, default=0.5e-3)
    ap.add_argument("--slab", type=float, nargs=2, default=[2.2e-3, 2.8e-3])
    ap.add_argument("--voxel", type=float, default=10e-6)
    ap.add_argument("--columns", type=int, default=5)
    a = ap.parse_args()
    p0, box = read_pack(a.before)
    p1, box1 = read_pack(a.after)
    order = np.argsort(p1["id"])
    idx = order[np.searchsorted(p1["id"][order], p0["id"])]
    if not np.array_equal(p1["id"][idx], p0["id"]):
        sys.exit("the packs do not hold the same grain ids")
    vol = 4.0 / 3.0 * np.pi * p0["r"] ** 3

    def inside(x, y):
        return (x > box[0] + a.rim) & (x < box[1] - a.rim) & (y > box[2] + a.rim) & (y < box[3] - a.rim)

    in0 = inside(p0["x"], p0["y"])
    in1 = inside(p1["x"][idx], p1["y"][idx])
    out_flow, in_flow = in0 & ~in1, ~in0 & in1
    print(f"grains over the footprint: {in0.sum()} before, {in1.sum()} after; "
          f"{out_flow.sum()} moved out to the rim, {in_flow.sum()} came in from it")
    print(f"net solid volume lost by the footprint to the rim: "
          f"{(vol[out_flow].sum() - vol[in_flow].sum()) / vol[in0].sum():.4%} of its solid")
    dxy = np.hypot(p1["x"][idx] - p0["x"], p1["y"][idx] - p0["y"])
    print(f"lateral displacement: median {np.median(dxy) * 1e6:.1f} um, 99th percentile {np.percentile(dxy, 99) * 1e6:.1f} um")
    for name, (p, b) in {"before": (p0, box), "after": (p1, box1)}.items():
        s = slab_porosity_map(p, box, a.slab[0], a.slab[1], a.voxel)
        n = a.columns
        cx = np.array_split(np.arange(s.shape[0]), n)
        cy = np.array_split(np.arange(s.shape[1]), n)
        grid = np.array([[1 - s[np.ix_(ix, iy)].mean() for iy in cy] for ix in cx])
        rim_v = int(round(a.rim / a.voxel))
        core = 1 - s[rim_v:-rim_v, rim_v:-rim_v].mean()
        rim_mask = np.ones(s.shape[:2], dtype=bool)
        rim_mask[rim_v:-rim_v, rim_v:-rim_v] = False
        rim = 1 - s[rim_mask].mean()
        print(f"{name}: slab z {a.slab[0] * 1e3:.2f}-{a.slab[1] * 1e3:.2f} mm porosity: footprint {core:.4f}, rim {rim:.4f}; "
              f"{n}x{n} columns (rows x, cols y):")
        for row in grid:
            print("   " + " ".join(f"{v:.3f}" for v in row))
        inner = grid[1:-1, 1:-1].mean()
        edge = np.concatenate([grid[0], grid[-1], grid[1:-1, 0], grid[1:-1, -1]]).mean()
        print(f"   inner columns {inner:.4f}, columns by the walls {edge:.4f}")


if __name__ == "__main__":
    main()
