#!/usr/bin/env python3
"""Write docs/reproduction.md from the runs of scripts/reproduce-paper.

    python3 scripts/reproduction_report.py OUT_DIR docs/reproduction.md

Every number in sedrock's column is read from a summary.json (or cracks.csv) under OUT_DIR; the
paper's numbers are the ones printed in the paper (../shared/paper, Jin, Patzek & Silin) and in
docs/tolerances.md, with the tolerances and reasons given there. A row whose run is missing says so;
rows that check an input, repeat another row, check a controller or follow from construction are
listed apart as checks and not counted. The pictures
are copied to docs/figures/reproduction/ beside the report.
"""
import csv
import json
import os
import shutil
import sys

from sensitivity_table import PAPER as PAPER_SIGMA_BAR  # σ̄ from the paper's Eqs. 18-19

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
                          "fig10d-kappa", "fig10e-kappa", "fig12", "biaxial", "cracks"]}
rows = []


def pct(v):
    return f"{100 * v:.1f}%"


def row(fig, quantity, paper, ours, tolerance, holds, note=""):
    """A reproduction: a figure of the paper that sedrock computes from its own physics."""
    rows.append((fig, quantity, paper, ours, tolerance, holds, note))


checks = []


def check(fig, quantity, paper, ours, tolerance, holds, why):
    """A check, listed apart and not counted among the reproductions: it tests an input, repeats
    another row, tests a controller, or follows from construction (`why` says which)."""
    checks.append((fig, quantity, paper, ours, tolerance, holds, why))


def yesno(ok):
    return "yes" if ok else "**no**"


def missing(fig, quantity, paper, run):
    row(fig, quantity, paper, f"(no run: {run}/summary.json missing)", "", "**not run**")


def points(fig, quantity, paper_frac, run, key, tol_pts, note="", why=None):
    s = S.get(run)
    if not s or s.get(key) is None:
        return missing(fig, quantity, pct(paper_frac), run)
    v = s[key]
    ok = abs(v - paper_frac) <= tol_pts / 100 + 1e-12
    if why:
        check(fig, quantity, pct(paper_frac), pct(v), f"±{tol_pts:g} points", yesno(ok), why)
    else:
        row(fig, quantity, pct(paper_frac), pct(v), f"±{tol_pts:g} points", yesno(ok), note)


def first_double(cl):
    """The first state at which the largest cluster is at least twice the random draws' median."""
    for f, big, med, mx in zip(cl["broken_fraction"], cl["largest"], cl["null_median"], cl["null_max"]):
        if big >= 2 * med and big > 2:
            return (f"; it first reaches twice the random median at {pct(f)} broken ({big} cracks against {med:g}, "
                    f"the largest draw {mx})")
    return ""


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
for fig, run, paper, same in [("Fig. 10a", "fig10a", 0.400, "Fig. 4"), ("Fig. 10b", "fig10b", 0.287, "Fig. 5")]:
    points(fig, "voxel porosity of the image (the layer, no cement)", paper, run, "porosity_after", 2.5,
           why=f"repeats the {same} row: the same pack imaged by sedrock-diagenesis instead of the DEM app")

# ---- Sec. III.C: cement and clay (Figs. 9, 10, 12) ----
points("Fig. 9, 10c", "porosity after cementation 1 (ξ = 1, ζ = 1, κ = 0.435)", 0.180, "fig9", "porosity_after", 2.0,
       (f"from {pct(S['fig9']['porosity_before'])} before cement") if S["fig9"] else "")
for fig, run, zeta, kappa, unit in [("Fig. 10d", "fig10d", 0, 7.9e-3, "mm"), ("Fig. 10e", "fig10e", -1, 1.46e-4, "mm²")]:
    # The porosity at the paper's own κ, in porosity points (a factor of two in κ spans many
    # points); the κ that gives 18% beside it.
    s, sk = S[run], S[run + "-kappa"]
    if not sk:
        missing(fig, f"porosity at the paper's κ (ζ = {zeta})", "18.0%", run + "-kappa")
        continue
    v = sk["porosity_after"]
    solved = f"; κ for 18.0%: {s['kappa']:.3g} {unit} ({s['kappa'] / kappa:.2f} × the paper's)" if s else ""
    row(fig, f"porosity at the paper's κ = {kappa:g} {unit} (ξ = 1, ζ = {zeta})", "18.0%", pct(v), "±2 points",
        yesno(abs(v - 0.18) <= 0.02 + 1e-12), f"the paper tuned κ by hand on its own pack{solved}")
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
    v = b["n_grains"]
    check("Fig. 13", "disks", "12,130", f"{v:,}", "±3%", yesno(abs(v / 12130 - 1) <= 0.03),
          "an input: the config asks for 12,130 disks")
    v = b["n_bonds"]
    row("Fig. 13", "contact bonds", "24,084", f"{v:,}", "±3%", yesno(abs(v / 24084 - 1) <= 0.03),
        f"{100 * (v / 24084 - 1):+.1f}%")
    row("Fig. 13", "2D porosity (Σ πR² over the box)", "≈ 0.155 (implied by the counts, not printed)",
        f"{b['porosity_2d']:.3f}", "—", "—",
        "sedrock's frictionless growth jams at the radii it reports (docs/compression-test.md)")
    e = b["strain_at_peak"]
    row("Fig. 15, 17c", "axial strain at the peak", "0.614%", f"{100 * e:.3f}%", "±10% (shape)",
        yesno(abs(e / 0.00614 - 1) <= 0.10), f"{100 * (e / 0.00614 - 1):+.0f}%")
    row("Fig. 15", "Young's modulus, peak σ1 (P3 = 28 MPa)", "not printed (fitted to a lab curve)",
        f"{b['youngs_modulus_pa'] / 1e9:.1f} GPa, {b['peak_stress_pa'] / 1e6:.1f} MPa (ν = {b['poisson_ratio']:.3f})",
        "—", "—")
    # Fig. 15 after the paper's fits: σ̄ = σ1/max σ1 at its ten states (issue 19).
    sb = b.get("sigma_bar_at_paper_strains")
    paper_sb = PAPER_SIGMA_BAR
    if sb:
        for x, v, p in zip(sb["strain"], sb["sigma_bar"], paper_sb):
            if v is None:
                row("Fig. 15", f"σ1/max σ1 at ε = {100 * x:.3f}%", f"{p:.3f}", "(past the record)", "±0.05", "**no**")
                continue
            ok = abs(v - p) <= 0.05 + 1e-12
            row("Fig. 15", f"σ1/max σ1 at ε = {100 * x:.3f}%", f"{p:.3f}", f"{v:.3f}", "±0.05", yesno(ok),
                "the paper's value from its Eqs. 18-19 at its own (ε, D) pairs, not printed by it" +
                ("" if ok else "; why: docs/compression-test.md, \"The curve after the peak\""))
    else:
        missing("Fig. 15", "σ1/max σ1 at the paper's ten strains", "Eqs. 18-19", "biaxial")
    # Coalescence on the cracks themselves: the largest cluster of cracks touching through a
    # shared grain, against as many bonds drawn at random.
    cl = b.get("crack_clusters")
    if cl:
        f0 = cl.get("onset_broken_fraction")
        e0 = cl.get("onset_strain")
        row("Fig. 17 text", "micro-cracks start to coalesce (largest cluster of touching cracks beyond chance)",
            "≈ 2.5% broken, before the peak",
            f"{pct(f0)} broken at ε = {100 * e0:.3f}%" if f0 is not None else "never beyond chance",
            "±1 point, before the peak", yesno(f0 is not None and abs(f0 - 0.025) <= 0.01 + 1e-12 and e0 <= e),
            "from this broken fraction on, the largest cluster of cracks sharing a grain exceeds the largest of "
            "each of 20 random draws of as many bonds (docs/compression-test.md)" + first_double(cl))
    else:
        missing("Fig. 17 text", "coalescence of the cracks", "≈ 2.5% broken", "biaxial")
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
    check("Sec. IV", "σ3 held at P3 while loading", "28 MPa", f"max deviation {pct(b['confining_stress_max_deviation'])}",
          "1%", yesno(b["confining_stress_max_deviation"] <= 0.01), "a controller: the lateral walls' servo")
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
                     "(docs/cracks.md: other ranges move D by ±0.3 at a state); D rises with strain (the Fig. 20 check)")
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
        check("Fig. 20", "D increases with strain (Spearman ρ over the states)", "always increases",
              f"ρ = {rho['rho']:.2f}", "ρ > 0.9", yesno(rho["rho"] > 0.9),
              "follows from construction: each state holds every crack of the one before, so N(a) never falls")
    # D at equal damage: the paper's last state (0.714%, D = 1.38) had about 7.5% of its bonds broken.
    pd = c.get("D_at_paper_final_damage")
    if pd and pd.get("D") is not None:
        row("Figs. 18-19, 22", "D at 7.5% of the bonds broken (the paper's 0.714%)", "1.38", f"{pd['D']:.2f}", "±0.2",
            yesno(abs(pd["D"] - 1.38) <= 0.2), f"reached at ε = {100 * pd['strain']:.3f}%; independent of this run's "
            "brittleness, which sets the strain at which a damage is reached")
    # D over the scaling range the local slopes show (not a reproduction: the paper gives no range).
    wide = [r for r in c["table"] if r["set"] == "paper" and r.get("scaling")]
    if wide:
        def dsc(r):
            sc = r["scaling"]
            return "none" if sc["D"] is None else f"{sc['D']:.2f}"
        row("Figs. 18-19", "D over the scaling range the local slopes show (1.8 decades counted), ε = 0.407 … 0.714%",
            "0.44 … 1.38", ", ".join(dsc(r) for r in wide), "—", "—",
            "each state's widest run of box sizes whose local slopes stay within 0.1 of its D; 'none': no power law "
            "over 0.6 decades (docs/cracks.md)")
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
    ("fig8", "fig8.png", "Fig. 8 — the cement of Eq. 16 in 2D (sedrock-fig8-demo)",
     "The paper: (a–c) ξ = 2, 0, −2 at ζ = 0 put the cement on the small grains, evenly, on the large ones; "
     "(d–f) ζ = 1, 0, −1 at ξ = 0 fill pore bodies, grow evenly, fill throats."),
    ("biaxial", "specimen.png", "Fig. 13 — the bonded specimen at the start of loading",
     "The paper: 12,130 disks, R ~ U[0.20, 0.26] mm in 40 × 60 mm, 24,084 contact bonds."),
    ("biaxial", "stress_strain.png", "Fig. 15 — stress against axial strain",
     "The paper: linear to about 0.4%, a rounded peak at 0.614%, then a drop."),
    ("biaxial", "stress_strain_normalized.png", "Fig. 15 normalized — σ1/max σ1 with the paper's points",
     "The paper's points: σ̄ from its Eqs. 18-19 at its ten (ε, D) pairs; they say its rock is still at 96% "
     "of its peak at 0.714%."),
    ("biaxial", "shear_band.png", "Fig. 16 — the shear band", "The paper: an inclined band (its lab photograph)."),
    ("biaxial", "crack_clusters.png", "Fig. 17 text — coalescence of the cracks",
     "The paper: \"when approximately 2.5% of the bonds are broken, micro-cracks start to interact and coalesce\"."),
    ("biaxial", "cracks_0.407pct.png", "Fig. 17a — micro-cracks at ε = 0.407%",
     "The paper: few micro-cracks, randomly distributed."),
    ("biaxial", "cracks_0.557pct.png", "Fig. 17b — micro-cracks at ε = 0.557%", "The paper: more, still scattered."),
    ("biaxial", "cracks_0.614pct.png", "Fig. 17c — micro-cracks at ε = 0.614% (the paper's peak)",
     "The paper: cracks start to link."),
    ("biaxial", "cracks_0.714pct.png", "Fig. 17d — micro-cracks at ε = 0.714%",
     "The paper: cracks along linear bands after the peak."),
    ("cracks", "boxcount_paper_pre_peak.png", "Fig. 18 — box counts before the peak",
     "The paper: N(a) against 1/a, D = 0.44 … 1.17 at 0.407 … 0.614%."),
    ("cracks", "boxcount_paper_post_peak.png", "Fig. 19 — box counts after the peak",
     "The paper: D = 1.17 … 1.38 at 0.614 … 0.714%."),
    ("cracks", "scaling_counts_paper_pre_peak.png", "Figs. 18-19 read closely — the wide count (1.8 decades), before the peak",
     "The paper counts over a range it does not give."),
    ("cracks", "scaling_counts_paper_post_peak.png", "Figs. 18-19 read closely — the wide count, after the peak",
     "The same after the peak."),
    ("cracks", "scaling_slopes_paper_pre_peak.png", "Figs. 18-19 read closely — local slopes of the wide count, before the peak",
     "The paper gives D as one slope per state; a fractal has local slopes that stay level over the sizes it is fitted on."),
    ("cracks", "scaling_slopes_paper_post_peak.png", "Figs. 18-19 read closely — local slopes of the wide count, after the peak",
     "The same after the peak."),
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
    ("biaxial", "crack_clusters.png"):
        ("What sedrock shows: the largest cluster of cracks sharing a grain against the broken fraction, beside "
         "as many bonds drawn at random" + first_double(b["crack_clusters"]) + "; it stays above every random draw "
         + (f"from {pct(b['crack_clusters']['onset_broken_fraction'])} on"
            if b["crack_clusters"].get("onset_broken_fraction") is not None else "at no broken fraction for good")
         + "." if b.get("crack_clusters") else ""),
    ("biaxial", "shear_band.png"):
        "What differs: the paper shows a photograph of a lab specimen beside its simulation; sedrock shows "
        "the non-affine displacement after the peak, where the band is the zone of large relative motion.",
    ("biaxial", "cracks_0.714pct.png"):
        (f"What differs: {100 * b.get('broken_fraction_at_0.714pct', 0):.1f}% of the bonds are broken here "
         "(paper ≈ 7.5%)." if b else ""),
    ("cracks", "D_vs_strain.png"):
        "What differs: sedrock's box sizes run from the mean crack length up (docs/cracks.md); the paper "
        "does not give its range, which sets the level of D.",
    ("cracks", "scaling_slopes_paper_pre_peak.png"):
        "What sedrock shows: the local slopes climb steadily from about 0.7 at 0.12 mm to 2 at 7 mm; the only "
        "stretch where they stay within 0.1 of one value is below about 1 mm, near the crack length, where D < 1. "
        "The paper's D > 1 comes from sizes where the slopes are still climbing (docs/cracks.md).",
    ("cracks", "scaling_counts_paper_pre_peak.png"):
        "What sedrock shows: filled dots are the sizes of each state's scaling range (its D in the legend), "
        "open circles the rest; at the largest sizes every box holds a crack and all states share one count.",
    ("cracks", "scaling_counts_paper_post_peak.png"):
        "What sedrock shows: the late states have no scaling range at all.",
    ("cracks", "scaling_slopes_paper_post_peak.png"):
        "What sedrock shows: after the peak too there is no level stretch above 1 mm.",
    ("biaxial", "stress_strain_normalized.png"):
        (f"What differs: sedrock's curve falls to {b['sigma_bar_at_paper_strains']['sigma_bar'][-1]:.2f} at 0.714%; "
         "the sensitivity study in docs/compression-test.md looks for why." if b.get("sigma_bar_at_paper_strains") and
         b["sigma_bar_at_paper_strains"]["sigma_bar"][-1] is not None else ""),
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
counted = held + len(failed)
checks_held = sum(1 for r in checks if r[5] == "yes")
REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
out_rel = os.path.relpath(os.path.abspath(OUT), REPO)
if out_rel.startswith(".."):  # outside the repository: name only its last part, never the machine's path
    out_rel = "…/" + os.path.basename(os.path.normpath(OUT))
with open(DOC + ".tmp", "w") as f:
    f.write("# Reproduction of the paper, figure by figure\n\n")
    f.write("Generated by `scripts/reproduce-paper` (which runs every config in `configs/paper/` at the paper's full "
            "scale) with `scripts/reproduction_report.py`, from the runs in `" + out_rel + "`. Every number in the "
            "sedrock column is read from a run's `summary.json`; nothing is copied by hand. Each tolerance and its "
            "reason: [tolerances.md](tolerances.md). Regenerate with `bash scripts/reproduce-paper`.\n\n")
    f.write(f"**{held} of the {counted} reproductions with a tolerance hold**; {len(failed)} do not or were not run "
            f"(marked, with the reason); {len(rows) - counted} more {'reports' if len(rows) - counted == 1 else 'report'} a "
            f"figure the paper shows without a number. "
            f"{len(checks)} checks (an input, a repeated row, a controller, or what follows from construction) "
            f"are listed apart below and not counted; {checks_held} of them hold.\n\n")
    f.write("## Reproductions\n\n")
    f.write("| figure | quantity | paper | sedrock | tolerance | holds | note |\n|---|---|---|---|---|---|---|\n")
    for r in rows:
        f.write("| " + " | ".join(str(x).replace("|", "/") for x in r) + " |\n")
    f.write("\n## Checks (not counted)\n\n")
    f.write("| figure | quantity | paper | sedrock | tolerance | holds | why it is a check |\n|---|---|---|---|---|---|---|\n")
    for r in checks:
        f.write("| " + " | ".join(str(x).replace("|", "/") for x in r) + " |\n")
    f.write("\n## Pictures\n\n")
    f.write("\n".join(pic_lines))
    f.write("\n## Runs\n\nEach run's command is in `scripts/reproduce-paper`; its log beside its folder.\n\n"
            "| run | config | wall time (s) | threads | version |\n|---|---|---|---|---|\n")
    configs = {"fig4": "fig4-sedimentation", "mono": "monodisperse-sedimentation", "fig5": "fig5-compaction",
               "fig5-shift": "fig5-shift", "fig10a": "fig10a-sediment-image", "fig10b": "fig10b-compaction-image",
               "fig9": "fig9-10c-cementation1", "fig10d": "fig10d-cementation2", "fig10e": "fig10e-cementation3",
               "fig10d-kappa": "fig10d-paper-kappa", "fig10e-kappa": "fig10e-paper-kappa",
               "fig12": "fig12-clay", "biaxial": "fig13-17-biaxial", "cracks": "fig18-22-cracks"}
    for k, s in S.items():
        if s:
            threads = s.get("threads")
            if threads is None and isinstance(s.get("config"), dict):
                threads = s["config"].get("threads", "")
            f.write(f"| {k} | `configs/paper/{configs[k]}.toml` | {s.get('wall_seconds', 0):.0f} | "
                    f"{'' if threads is None else threads} | {s.get('version', '')} |\n")
os.replace(DOC + ".tmp", DOC)
print(f"{DOC}: {held} of {counted} reproductions with a tolerance hold ({len(rows)} rows); "
      f"{checks_held} of {len(checks)} checks hold")
