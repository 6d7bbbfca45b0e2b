"""Settle grains under gravity, compact the pack by a wall, plot both porosity profiles.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/sediment_and_compact.py [OUT] [GRAINS]
"""
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import sedrock

out = sys.argv[1] if len(sys.argv) > 1 else "out-python"
grains = int(sys.argv[2]) if len(sys.argv) > 2 else 2000  # the paper's Fig. 4 has 14,000
side = 5e-3 * (grains / 14000) ** 0.5  # the paper's 5 x 5 mm footprint, scaled to keep its 4.6 mm height
settled = sedrock.run("sediment", {"seed": 1, "pack": {"grains": grains, "box_m": [0, side, 0, side, 0, 6e-3]}},
                      f"{out}/1-sediment")
compacted = sedrock.run("compact", {"compact": {"pack": f"{out}/1-sediment/pack.csv", "reduction": 0.188}},
                        f"{out}/2-compact")
fig, ax = plt.subplots(figsize=(4.5, 5))
for s, name in ((settled, "settled"), (compacted, "compacted by 18.8%")):
    z_mm, phi = np.array(s["porosity_profile_z"]).T
    ax.plot(phi, z_mm * 1e3, label=f"{name}: {s['porosity_layer']:.3f} in the layer")
ax.set(xlabel="porosity of the slice", ylabel="height z (mm)", title=f"{grains} grains (sedrock {sedrock.__version__})")
ax.legend(loc="lower left", fontsize=8)
fig.tight_layout()
fig.savefig(f"{out}/porosity_profiles.png", dpi=120)
print(f"{out}/porosity_profiles.png")
