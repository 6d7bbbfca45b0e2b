"""The stress-strain curve of a compression test and the box-counting dimension of its cracks, D(strain).

    PYTHONPATH=build/python /usr/bin/python3 examples/python/compression_curve.py DIR
DIR is the --out of a sedrock-biaxial run (2D): stress_strain.csv and cracks.csv (its '# box' line the specimen).
"""
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import sedrock

d = sys.argv[1]
table = lambda path: np.genfromtxt([l for l in open(path) if not l.startswith("#")], delimiter=",", names=True,
                                   dtype=None, encoding="utf-8")  # columns by name, '#' lines skipped
curve, cracks = table(f"{d}/stress_strain.csv"), table(f"{d}/cracks.csv")
box = next([float(v) for v in line.split()[2:6]] for line in open(f"{d}/cracks.csv") if line.startswith("# box"))
# A 2D crack: a segment across its bond's normal (nx, ny), centred at (x, y), length_m long.
half = 0.5 * cracks["length_m"]
seg = np.column_stack([cracks["x_m"] + half * cracks["ny"], cracks["y_m"] - half * cracks["nx"],
                       cracks["x_m"] - half * cracks["ny"], cracks["y_m"] + half * cracks["nx"]])
sizes = sedrock.box_sizes((box[1] - box[0]) / 8, np.mean(cracks["length_m"]), 2.0)
strains = [e for e in np.linspace(0, curve["axial_strain"].max(), 12)[1:] if (cracks["axial_strain"] <= e).sum() >= 20]
D = [sedrock.fit_box_counting(sizes, sedrock.box_count_segments(seg[cracks["axial_strain"] <= e], box, sizes)["count"])["dimension"]
     for e in strains]
fig, (a, b) = plt.subplots(1, 2, figsize=(9, 3.8))
a.plot(curve["axial_strain"] * 100, curve["sigma1_pa"] / 1e6)
a.set(xlabel="axial strain (%)", ylabel="axial stress σ1 (MPa)", title="stress-strain (Fig. 15)")
b.plot(np.array(strains) * 100, D, "o-")
b.set(xlabel="axial strain (%)", ylabel="box-counting dimension D", title="D of the cracks (Figs. 18-19)")
fig.tight_layout()
fig.savefig(f"{d}/curve_and_D.png", dpi=110)
print(f"{d}/curve_and_D.png")
