#!/usr/bin/env python3
"""The k–φ table and plot of scripts/transport-k-phi.sh: every run's porosity, k_z, F_z and m, over
the Fontainebleau trend of Bourbié & Zinszner (1985), k = 0.303 φ^3.05 mD with φ in percent (valid
above about 9%). Writes OUT/k-phi.csv, OUT/k-phi.md (a Markdown table) and OUT/k-phi.png.
    python3 scripts/k_phi_plot.py OUT"""
import json
import os
import sys

out = sys.argv[1]
rows = []
for line in open(os.path.join(out, "commands.txt")):
    name, command = line.rstrip("\n").split("|", 1)
    s = json.load(open(os.path.join(out, "flow", name, "summary.json")))
    phi = s["porosity"]
    k_md = s["permeability_darcy"]["z"] * 1e3
    trend = 0.303 * (100 * phi) ** 3.05
    rows.append({"run": name, "porosity": phi, "k_md": k_md, "trend_md": trend, "ratio": k_md / trend,
                 "F": s["formation_factor"]["z"], "m": s["archie_exponent"]["z"],
                 "steps": s["iterations"]["flow"]["z"], "converged": s["converged"]["flow"]["z"], "command": command})
with open(os.path.join(out, "k-phi.csv"), "w") as f:
    f.write("run,porosity,k_z_md,trend_md,k_over_trend,F_z,m,steps,converged\n")
    for r in rows:
        f.write("{run},{porosity:.4f},{k_md:.4g},{trend_md:.4g},{ratio:.3f},{F:.4g},{m:.3f},{steps},{converged}\n".format(**r))
with open(os.path.join(out, "k-phi.md"), "w") as f:
    f.write("| run | φ | k_z (mD) | trend (mD) | k / trend | F_z | m | command |\n|---|---|---|---|---|---|---|---|\n")
    for r in rows:
        f.write("| {run} | {porosity:.3f} | {k_md:.4g} | {trend_md:.4g} | {ratio:.2f} | {F:.3g} | {m:.2f} | `{command}` |\n".format(**r))
print(open(os.path.join(out, "k-phi.md")).read())
try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import matplotlib.ticker
except ImportError:
    sys.exit("python3-matplotlib is needed for the plot (apt-get install python3-matplotlib); the table is written")
fig, ax = plt.subplots(figsize=(7, 5), dpi=110)
phis = [p / 10 for p in range(50, 451)]
ax.plot(phis, [0.303 * p ** 3.05 for p in phis], "k-", lw=1.5, label="Fontainebleau trend, Bourbié & Zinszner (1985)")
ax.plot(phis, [0.303 * p ** 3.05 / 3 for p in phis], "k:", lw=0.8, label="trend / 3 and × 3")
ax.plot(phis, [0.303 * p ** 3.05 * 3 for p in phis], "k:", lw=0.8)
groups = [("sediment", "o", "tab:blue", "after sedimentation"), ("compact", "s", "tab:orange", "after compaction (5, 10, 18.8%)"),
          ("cement-zeta1-", "D", "tab:green", "cement ζ = 1 (10–22%)"), ("cement-zeta0-", "^", "tab:red", "cement ζ = 0"),
          ("cement-zeta-1-", "v", "tab:purple", "cement ζ = −1")]
for prefix, marker, colour, label in groups:
    pts = [r for r in rows if r["run"].startswith(prefix)]
    if pts:
        ax.plot([100 * r["porosity"] for r in pts], [r["k_md"] for r in pts], marker, color=colour, ms=7, label=label, ls="none")
ax.axvspan(5, 9, color="0.92", zorder=0)
ax.text(0.02, 0.03, "φ < 9%: outside the trend's range", transform=ax.transAxes, fontsize=8, color="0.4")
ax.set_xscale("log")
ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
ax.set_yscale("log")
ax.set_xlim(5, 45)
ax.set_xticks([5, 10, 15, 20, 30, 40])
ax.set_xticklabels(["5", "10", "15", "20", "30", "40"])
ax.set_xlabel("porosity φ (%)")
ax.set_ylabel("permeability k_z (mD)")
ax.set_title("sedrock's rock along the chain against the Fontainebleau k–φ trend")
ax.grid(True, which="both", ls=":", lw=0.5)
ax.legend(fontsize=8, loc="lower right")
fig.tight_layout()
fig.savefig(os.path.join(out, "k-phi.png"))
print("wrote", os.path.join(out, "k-phi.png"))
