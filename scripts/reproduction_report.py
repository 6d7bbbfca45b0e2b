#!/usr/bin/env python3
"""Write docs/reproduction.md from the runs of scripts/reproduce-paper.

    python3 scripts/reproduction_report.py OUT_DIR docs/reproduction.md

Every number in sedrock's column is read from a summary.json (or cracks.csv) under OUT_DIR; the
paper's numbers are the ones printed in the paper (../shared/paper, Jin, Patzek & Silin) and in
DESIGN.md's table, with DESIGN.md's tolerances. A row whose run is missing says so. The pictures
are copied to docs/figures/reproduction/ beside the report.
"""
import csv
import json
import os
import shutil
import sys

OUT, DOC = sys.argv[1], sys.argv[2]
FIG_DIR = os.path.join(os.path.dirname(DOC), "figures", "reproduction")


def load(run):
    path = os.path.join(OUT, run, "summary.json")
    try:
        with open(path) as f:
            return json.load(f)
    except OSError:
        return None


S = {r: load(r) for r in ["fig4", "mono", "fig5", "fig5-shift", "fig10a", "fig10b", "fig9", "fig10d", "fig10e",
                          "fig12", "biaxial", "cracks"]}
rows = []


def pct(v):
    return f"{100 * v:.1f}%"


def row(fig, quantity, paper, ours, tolerance, holds, note=""):
    rows.append((fig, quantity, paper, ours, tolerance, holds, note))


def yesno(ok):
    return "yes" if ok else "**no**"


def missing(fig, quantity, paper, run):
    row(fig, quantity, paper, f"(no run: {run}/summary.json missing)", "", "**not run**")


def points(fig, quantity, paper_frac, run, key, tol_pts, note=""):
    s = S.get(run)
    if not s or s.get(key) is None:
        return missing(fig, quantity, pct(paper_frac), run)
    v = s[key]
    ok = abs(v - paper_frac) <= tol_pts / 100 + 1e-12
    row(fig, quantity, pct(paper_frac), pct(v), f"±{tol_pts:g} points", yesno(ok), note)


# ---- Sec. III.A: sedimentation (Fig. 4) ----
s = S["fig4"]
if s:
    h = s["pack_surface_height_m"]
    row("Fig. 4", "bed surface height (14,000 grains)", "4.63 mm", f"{h * 1e3:.2f} mm", "±3%",
        yesno(abs(h / 4.63e-3 - 1) <= 0.03),
        "" if abs(h / 4.63e-3 - 1) <= 0.03 else
        f"{100 * (h / 4.63e-3 - 1):+.1f}%: the paper does not say how it measured the height; sedrock's is the "
        "height where the horizontally averaged solid fraction falls to half its bulk value "
        "(docs/depositional-results.md); its top grain is at "
        f"{s['pack_height_m'] * 1e3:.2f} mm")
else:
    missing("Fig. 4", "bed surface height", "4.63 mm", "fig4")
points("Fig. 4, 10a", "porosity after sedimentation (golden layer, 5 µm voxels)", 0.400, "fig4", "porosity_layer", 2.5,
       (f"the paper's own 0.6 mm region: {pct(S['fig4']['porosity_region'])} (about 30 grains, ±1.5 points of "
        "scatter between realizations)") if S["fig4"] else "")
points("Sec. III.A", "monodisperse sedimentation porosity (R = 0.1 mm)", 0.419, "mono", "porosity_layer", 2.0,
       "the paper's experiment: 40.2%, simulations 40 ± 2%")

# ---- Sec. III.B: compaction (Fig. 5) ----
points("Fig. 5, 10b", "porosity after 18.8% bulk volume reduction, top wall", 0.287, "fig5", "porosity_layer", 2.5,
       (f"the paper's 0.6 mm region: {pct(S['fig5']['porosity_region'])}; the walled box's frictional side "
        "walls carry load (Janssen), a periodic box gives 28.7% (docs/depositional-results.md)") if S["fig5"] else "")
points("Sec. III.B", "porosity after the proportional vertical shift", 0.306, "fig5-shift", "porosity_layer", 2.5)
for fig, run, paper in [("Fig. 10a", "fig10a", 0.400), ("Fig. 10b", "fig10b", 0.287)]:
    points(fig, "voxel porosity of the image (the layer, no cement)", paper, run, "porosity_after", 2.5)

# ---- Sec. III.C: cement and clay (Figs. 9, 10, 12) ----
points("Fig. 9, 10c", "porosity after cementation 1 (ξ = 1, ζ = 1, κ = 0.435)", 0.180, "fig9", "porosity_after", 2.0,
       (f"from {pct(S['fig9']['porosity_before'])} before cement") if S["fig9"] else "")
for fig, run, zeta, kappa, unit in [("Fig. 10d", "fig10d", 0, 7.9e-3, "mm"), ("Fig. 10e", "fig10e", -1, 1.46e-4, "mm²")]:
    s = S[run]
    if not s:
        missing(fig, f"κ for 18% at ζ = {zeta}", f"{kappa:g} {unit}", run)
        continue
    k = s["kappa"]
    ratio = k / kappa
    row(fig, f"κ that brings the layer to 18.0% (ξ = 1, ζ = {zeta})", f"{kappa:g} {unit}", f"{k:.3g} {unit} "
        f"(porosity {pct(s['porosity_after'])})", "factor of 2", yesno(0.5 <= ratio <= 2),
        f"ratio {ratio:.2f}; the paper tuned κ by hand on its own pack")
# Sec. III.C text on ζ: pore surface-to-volume ratio and connectivity fall as ζ goes from 1 to -1.
zs = [(1, S["fig9"]), (0, S["fig10d"]), (-1, S["fig10e"])]
if all(z[1] for z in zs):
    sv = [z[1]["specific_surface_per_m"] / z[1]["porosity_after"] for z in zs]
    row("Figs. 8d-f, 10c-e text", "pore surface / pore volume at ζ = 1, 0, −1", "falls as ζ decreases",
        ", ".join(f"{v / 1e3:.0f}" for v in sv) + " /mm", "monotone", yesno(sv[0] > sv[1] > sv[2]))
    cf = [min(z[1]["connected_porosity"].values()) / z[1]["porosity_after"] for z in zs]
    row("Figs. 10c-e, 11 text", "connected share of the pore space at ζ = 1, 0, −1", "less connected as ζ decreases",
        ", ".join(f"{100 * v:.2f}%" for v in cf), "monotone", yesno(cf[0] > cf[1] > cf[2]),
        "6-connected pore voxels reaching both faces, the smallest over x, y, z")
s = S["fig12"]
if s:
    row("Fig. 12", "porosity with 3% lining and 2% filling clay (κ solved for 18%)", "(no number: a 2D picture)",
        f"{pct(s['porosity_after'])}, clay {pct(s['clay_fraction'])}, κ {s['kappa']:.3g}", "—", "picture only")
else:
    missing("Fig. 12", "clay", "picture", "fig12")

# ---- Sec. IV: the compression test (Figs. 13-17, 22) ----
b = S["biaxial"]
if b:
    for q, paper, key in [("disks", 12130, "n_grains"), ("contact bonds", 24084, "n_bonds")]:
        v = b[key]
        row("Fig. 13", q, f"{paper:,}", f"{v:,}", "±3%", yesno(abs(v / paper - 1) <= 0.03), f"{100 * (v / paper - 1):+.1f}%")
    row("Fig. 13", "2D porosity (Σ πR² over the box)", "≈ 0.155 (implied by the counts, not printed)",
        f"{b['porosity_2d']:.3f}", "—", "—",
        "sedrock's frictionless growth jams at the radii it reports (docs/compression-test.md)")
    e = b["strain_at_peak"]
    row("Fig. 15, 17c", "axial strain at the peak", "0.614%", f"{100 * e:.3f}%", "±10% (shape)",
        yesno(abs(e / 0.00614 - 1) <= 0.10), f"{100 * (e / 0.00614 - 1):+.0f}%")
    row("Fig. 15", "Young's modulus, peak σ1 (P3 = 28 MPa)", "not printed (fitted to a lab curve)",
        f"{b['youngs_modulus_pa'] / 1e9:.1f} GPa, {b['peak_stress_pa'] / 1e6:.1f} MPa (ν = {b['poisson_ratio']:.3f})",
        "—", "—")
    e25 = b.get("strain_at_2.5pct_broken")
    row("Fig. 17 text", "micro-cracks coalesce at ≈ 2.5% broken, before the peak", "before 0.614%",
        f"{100 * e25:.3f}%" if e25 is not None else "never reached", "before the peak",
        yesno(e25 is not None and e25 <= e))
    f714 = b.get("broken_fraction_at_0.714pct")
    if f714 is not None:
        row("Fig. 22", "broken bonds at ε = 0.714%", "≈ 7.5%", pct(f714), "±2.5 points", yesno(abs(f714 - 0.075) <= 0.025),
            f"at 1.16 ε_peak (the paper's 0.714/0.614): {pct(b['broken_fraction_at_1.16_peak'])}")
    # "most of the broken bonds are developed after the axial strain reaches 0.6%"
    try:
        with open(os.path.join(OUT, "biaxial", "cracks.csv")) as f:
            eps = [float(r["axial_strain"]) for r in csv.DictReader(l for l in f if not l.startswith("#"))]
        late = sum(1 for x in eps if x >= 0.006) / len(eps) if eps else 0
        row("Fig. 22 text", "breaks at ε ≥ 0.6% (of all breaks to the run's end)", "most", pct(late), "> 50%",
            yesno(late > 0.5), f"the run ends at {100 * b['final_axial_strain']:.2f}%")
    except OSError:
        pass
    band = b.get("postpeak_crack_axis_from_load_deg")
    row("Fig. 16", "shear band: inclination from the load axis (the strip densest in post-peak cracks)",
        "inclined band (photograph)", f"{band:.0f}°" if band is not None else "no post-peak cracks", "25–65°",
        yesno(band is not None and 25 <= band <= 65),
        "Mohr–Coulomb 45° − φ/2 = 29.5° for μ = 0.6; see the picture below")
    row("Sec. IV", "σ3 held at P3 while loading", "28 MPa", f"max deviation {pct(b['confining_stress_max_deviation'])}",
        "1%", yesno(b["confining_stress_max_deviation"] <= 0.01))
else:
    missing("Figs. 13-17", "the compression test", "", "biaxial")

# ---- Figs. 18-21, Eq. 17: fractal dimension ----
c = S["cracks"]
if c:
    for r in c["paper_comparison"]:
        d = r.get("D_at_paper_strain")
        dp = r.get("D_at_same_fraction_of_peak")
        if d is None:
            row("Figs. 18-19", f"D at ε = {100 * r['paper_strain']:.3f}%", f"{r['paper_D']:.2f}",
                "(no D: beyond the record or too few box sizes)", "±0.2", "**no**")
            continue
        ok = abs(d - r["paper_D"]) <= 0.2
        note = f"at the same fraction of this run's peak strain: {dp:.2f}" if dp is not None else ""
        if not ok:
            note += ("; why: the level of D depends on the range of box sizes, which the paper does not give "
                     "(docs/cracks.md: other ranges move D by ±0.3 at a state); the trend holds (Fig. 20 row)")
        row("Figs. 18-19", f"D at ε = {100 * r['paper_strain']:.3f}%", f"{r['paper_D']:.2f}", f"{d:.2f}", "±0.2",
            yesno(ok), note)
    cr = c.get("D_crosses_1")
    peak = (S["biaxial"] or {}).get("strain_at_peak")
    near = bool(cr and peak and 0.8 * peak <= cr["strain"] <= 1.2 * peak)
    row("Figs. 18-20", "D crosses 1", "near the peak (0.557-0.585%, 0.91-0.95 ε_peak)",
        f"at {100 * cr['strain']:.3f}% ({cr['strain'] / peak:.2f} ε_peak)" if cr and peak else "never",
        "0.8-1.2 ε_peak (ours)", yesno(near))
    rho = c.get("spearman_D_strain")
    if rho:
        row("Fig. 20", "D increases with strain (Spearman ρ over the states)", "always increases", f"ρ = {rho['rho']:.2f}",
            "ρ > 0.9", yesno(rho["rho"] > 0.9))
    for name, eq, label, paper in [("eq17", "Eq. 17", "D = a(100ε)² + b(100ε) + c", "a = −1.40, b = 4.90, c = −1.35"),
                                   ("eq18", "Eq. 18", "pre-peak D = a σ̄² + b σ̄ + c", "a = 18.88, b = −30.23, c = 12.43"),
                                   ("eq19", "Eq. 19", "post-peak D = a σ̄² + b σ̄ + c", "a = 63.99, b = −130.53, c = 67.71")]:
        f = c["fits"].get(name, {})
        if f.get("a") is None:
            row(eq, label, paper, "(too few states to fit)", "—", "—")
            continue
        row(eq, label, paper, f"a = {f['a']:.2f}, b = {f['b']:.2f}, c = {f['c']:.2f} (R² {f['r2']:.2f})", "—", "—",
            f"largest difference from the paper's curve over the fitted range: {f['max_difference_from_paper']:.2f}; "
            "the paper did not study the coefficients' universality")
else:
    missing("Figs. 18-22", "fractal dimension", "", "cracks")

# ---- pictures ----
LAYER_NOTE = ("What differs: sedrock shows the section through the middle of the golden layer (4 × 0.6 mm, "
              "5 µm voxels; grain grey, cement black, pore white, as Fig. 8; clay ochre), where the paper shows its 0.6 mm "
              "cube in 3D (Fig. 10) and its central section (Fig. 11); the 3D views of the central 0.6 mm are "
              "below the sections.")
RENDER_NOTE = ("Rendered offscreen by ParaView (`scripts/render-3d.py` under `xvfb-run -a pvbatch`, run by "
               "`scripts/reproduce-paper` when ParaView is installed: `bash scripts/install-deps.sh --pictures`).")
pictures = [
    ("render", "fig4-pack3d.png", "Fig. 4 — the pack after sedimentation, in 3D",
     "The paper: 14,000 grains settled in the 5 × 5 × 6 mm box, bed surface at 4.63 mm."),
    ("render", "fig5-pack3d.png", "Fig. 5 — the pack after compaction, in 3D",
     "The paper: the same pack after 18.8% bulk volume reduction by the top wall."),
    ("render", "fig10b-image3d.png", "Fig. 10b — the compacted pack's image, in 3D (0.6 mm cube)",
     "The paper: its 0.6 mm cube after compaction, φ = 28.7%."),
    ("render", "fig9-image3d.png", "Fig. 10c — cementation 1 in 3D (0.6 mm cube)",
     "The paper: its 0.6 mm cube after cementation 1, φ = 18.0%."),
    ("render", "fig10e-image3d.png", "Fig. 10e — cementation 3 (ζ = −1) in 3D (0.6 mm cube)",
     "The paper: the cement of cementation 3 in its 0.6 mm cube."),
    ("fig10a", "section_xz.png", "Fig. 10a / 11a — after sedimentation",
     "The paper: grains barely interpenetrate after sedimentation, φ = 40.0%."),
    ("fig10b", "section_xz.png", "Fig. 10b / 11b — after compaction",
     "The paper: small interpenetrations appear after compaction, φ = 28.7%."),
    ("fig9", "section_xz.png", "Fig. 9 / 10c / 11c — cementation 1 (ξ = 1, ζ = 1, κ = 0.435)",
     "The paper: cement (black) grows toward the pore bodies; the pore space stays connected."),
    ("fig10d", "section_xz.png", "Fig. 10d / 11d — cementation 2 (ζ = 0)", "The paper: uniform overgrowth."),
    ("fig10e", "section_xz.png", "Fig. 10e / 11e — cementation 3 (ζ = −1)",
     "The paper: cement fills the throats first; the pore space is less connected."),
    ("fig12", "section_xz.png", "Fig. 12 — pore-lining and pore-filling clay", "The paper shows the 2D analogue only."),
    ("biaxial", "stress_strain.png", "Fig. 15 — stress against axial strain",
     "The paper: linear to about 0.4%, a rounded peak at 0.614%, then a drop."),
    ("biaxial", "shear_band.png", "Fig. 16 — the shear band", "The paper: an inclined band (its lab photograph)."),
    ("biaxial", "cracks_0.714pct.png", "Fig. 17d — micro-cracks at ε = 0.714%",
     "The paper: cracks along linear bands after the peak."),
    ("cracks", "D_vs_strain.png", "Fig. 20 — D against axial strain", "The paper: D rises through 1 near the peak."),
    ("cracks", "D_vs_stress.png", "Fig. 21 — D against axial stress", "The paper: D rises to the peak and beyond it."),
    ("cracks", "DP_vs_strain.png", "Fig. 22 — damage DP against axial strain", "The paper: about 7.5% at 0.714%."),
]
b = S["biaxial"] or {}
c = S["cracks"] or {}
DIFFERS = {
    ("biaxial", "stress_strain.png"):
        (f"What differs: the peak comes at {100 * b['strain_at_peak']:.3f}% (paper 0.614%) at σ1 = "
         f"{b['peak_stress_pa'] / 1e6:.0f} MPa; the paper prints no stress, only the curve's shape, fitted "
         "to a lab test." if b else ""),
    ("biaxial", "shear_band.png"):
        "What differs: the paper shows a photograph of a lab specimen beside its simulation; sedrock shows "
        "the non-affine displacement after the peak, where the band is the zone of large relative motion.",
    ("biaxial", "cracks_0.714pct.png"):
        (f"What differs: {100 * b.get('broken_fraction_at_0.714pct', 0):.1f}% of the bonds are broken here "
         "(paper ≈ 7.5%)." if b else ""),
    ("cracks", "D_vs_strain.png"):
        "What differs: sedrock's box sizes run from the mean crack length up (docs/cracks.md); the paper "
        "does not give its range, which sets the level of D.",
}
_dd = [r["D_at_paper_strain"] - r["paper_D"] for r in c.get("paper_comparison", []) if r.get("D_at_paper_strain") is not None]
if _dd:
    DIFFERS[("cracks", "D_vs_strain.png")] = (
        f"What differs: D rises like the paper's but lies {min(_dd):+.2f} to {max(_dd):+.2f} from it over the "
        "ten states; sedrock's box sizes run from the mean crack length up to 5 mm (docs/cracks.md), and the "
        "paper does not give its range, which sets the level of D.")
os.makedirs(FIG_DIR, exist_ok=True)
pic_lines = []
for run, name, title, paper_says in pictures:
    src = os.path.join(OUT, run, name)
    if not os.path.isfile(src):
        pic_lines.append(f"### {title}\n(no picture: `{run}/{name}` was not produced)\n")
        continue
    dst_name = f"{run}-{name}"
    shutil.copyfile(src, os.path.join(FIG_DIR, dst_name))
    differs = (LAYER_NOTE if name.startswith("section") else
               RENDER_NOTE if run == "render" else DIFFERS.get((run, name), ""))
    pic_lines.append(f"### {title}\n{paper_says} {differs} (The paper's images are not in this repository, only "
                     f"its text: the comparison is with its captions.)\n\n![{title}](figures/reproduction/{dst_name})\n")

held = sum(1 for r in rows if r[5] == "yes")
failed = [r for r in rows if r[5] in ("**no**", "**not run**")]
checked = held + len(failed)
with open(DOC + ".tmp", "w") as f:
    f.write("# Reproduction of the paper, figure by figure\n\n")
    f.write("Generated by `scripts/reproduce-paper` (which runs every config in `configs/paper/` at the paper's full "
            "scale) with `scripts/reproduction_report.py`, from the runs in its output folder (`" + os.path.basename(os.path.normpath(OUT)) + "`). Every number in the "
            "sedrock column is read from a run's `summary.json`; nothing is copied by hand. Tolerances are those "
            "of `DESIGN.md` (\"shape\" rows: ours, stated). Regenerate with `bash scripts/reproduce-paper`.\n\n")
    f.write(f"**{held} of the {checked} rows with a tolerance hold**; {len(failed)} do not or were not run (marked, "
            f"with the reason); {len(rows) - checked} more report a figure the paper shows without a number.\n\n")
    f.write("| figure | quantity | paper | sedrock | tolerance | holds | note |\n|---|---|---|---|---|---|---|\n")
    for r in rows:
        f.write("| " + " | ".join(str(x).replace("|", "/") for x in r) + " |\n")
    f.write("\n## Pictures\n\n")
    f.write("\n".join(pic_lines))
    f.write("\n## Runs\n\nEach run's command is in `scripts/reproduce-paper`; its log beside its folder.\n\n"
            "| run | config | wall time (s) | threads | version |\n|---|---|---|---|---|\n")
    configs = {"fig4": "fig4-sedimentation", "mono": "monodisperse-sedimentation", "fig5": "fig5-compaction",
               "fig5-shift": "fig5-shift", "fig10a": "fig10a-sediment-image", "fig10b": "fig10b-compaction-image",
               "fig9": "fig9-10c-cementation1", "fig10d": "fig10d-cementation2", "fig10e": "fig10e-cementation3",
               "fig12": "fig12-clay", "biaxial": "fig13-17-biaxial", "cracks": "fig18-22-cracks"}
    for k, s in S.items():
        if s:
            threads = s.get("threads")
            if threads is None and isinstance(s.get("config"), dict):
                threads = s["config"].get("threads", "")
            f.write(f"| {k} | `configs/paper/{configs[k]}.toml` | {s.get('wall_seconds', 0):.0f} | "
                    f"{'' if threads is None else threads} | {s.get('version', '')} |\n")
os.replace(DOC + ".tmp", DOC)
print(f"{DOC}: {held} of {checked} rows with a tolerance hold ({len(rows)} rows)")
