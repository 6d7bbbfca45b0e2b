"""Cement a compacted pack (Eq. 16) and draw three sections of the image, with a legend and a scale bar.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/cemented_sections.py PACK.csv [OUT]
"""
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
from matplotlib.colors import ListedColormap
from matplotlib.patches import Patch

import sedrock

pack, out = sys.argv[1], sys.argv[2] if len(sys.argv) > 2 else "out-python/3-cement"
x0, x1, y0, y1, z0, z1 = sedrock.read_pack(pack).box
cx, cy = (x0 + x1) / 2, (y0 + y1) / 2  # a 0.6 mm cube at the footprint's centre, 2.2-2.8 mm high
region = [cx - 3e-4, cx + 3e-4, cy - 3e-4, cy + 3e-4, 2.2e-3, 2.8e-3]
s = sedrock.run("diagenesis", {"pack": pack, "region_m": region, "target_porosity": 0.18}, out)
labels, h, origin = sedrock.read_labels(f"{out}/labels.tif")
colours = ListedColormap(["white", "0.6", "black", "#cc8c28"])  # pore, grain, cement, clay
fig, axes = plt.subplots(1, 3, figsize=(11, 4))
nz, ny, nx = labels.shape
for ax, (name, section) in zip(axes, (("xy", labels[nz // 2]), ("xz", labels[:, ny // 2, :]), ("yz", labels[:, :, nx // 2]))):
    ax.imshow(section, cmap=colours, vmin=0, vmax=3, origin="lower", interpolation="nearest")
    bar = 100e-6 / h  # a 100 µm scale bar, in voxels
    ax.plot([5, 5 + bar], [5, 5], color="red", lw=3)
    ax.text(5, 9, "100 µm", color="red")
    ax.set(title=f"{name} section", xticks=[], yticks=[])
fig.legend(handles=[Patch(facecolor=c, edgecolor="k", label=n) for c, n in
                    zip(["white", "0.6", "black", "#cc8c28"], ["pore", "grain", "cement", "clay"])], loc="lower center", ncol=4)
fig.suptitle(f"porosity {sedrock.porosity(labels):.3f} (kappa {s['kappa']:.3g}), voxel {h * 1e6:g} µm")
fig.savefig(f"{out}/sections.png", dpi=110)
print(f"{out}/sections.png")
