#!/usr/bin/env python3
"""The post-peak sensitivity table (issue 19, part 1) from the runs of scripts/postpeak-sensitivity.sh.

    python3 scripts/sensitivity_table.py OUT VARIANT...

For each variant OUT/VARIANT/summary.json (sedrock-biaxial's): σ̄ = σ1/max σ1 at the paper's ten
strains (`sigma_bar_at_paper_strains`), the strain at the peak ("none by" the run's end strain when
q never fell 5% below its maximum), the peak σ1 (the largest), the broken fraction at
0.714%, and the rms difference from the paper's σ̄ (from its Eqs. 18-19 at its own (ε, D) pairs,
docs/compression-test.md). Prints Markdown; standard library only.
"""
import json
import math
import sys

# σ̄ implied by the paper's Eqs. 18-19 at its Figs. 18-19 (ε, D) pairs: the larger root of Eq. 18
# before the peak, 1 at the peak, the smaller root of Eq. 19 after it.
PAPER = [0.877, 0.933, 0.955, 0.985, 0.999, 1.0, 0.983, 0.974, 0.966, 0.959]
STRAINS_PCT = [0.407, 0.495, 0.523, 0.557, 0.585, 0.614, 0.633, 0.660, 0.689, 0.714]


def row(name, s):
    bar = s["sigma_bar_at_paper_strains"]["sigma_bar"]
    diffs = [b - p for b, p in zip(bar, PAPER) if b is not None]
    post = [b - p for b, p, e in zip(bar, PAPER, STRAINS_PCT) if b is not None and e > 0.614]
    rms = math.sqrt(sum(d * d for d in diffs) / len(diffs)) if diffs else float("nan")
    rms_post = math.sqrt(sum(d * d for d in post) / len(post)) if post else float("nan")
    f714 = s.get("broken_fraction_at_0.714pct", -1)
    cells = [name] + ["–" if b is None else f"{b:.3f}" for b in bar]
    peak = f"{100 * s['strain_at_peak']:.3f}" if s.get("peak_found") else f"none by {100 * s['final_axial_strain']:.2f}"
    cells += [peak, f"{s['peak_stress_pa'] / 1e6:.1f}",
              "–" if f714 is None or f714 < 0 else f"{100 * f714:.2f}", f"{rms:.3f}", f"{rms_post:.3f}"]
    return cells


def main(argv):
    if len(argv) < 3:
        sys.exit("usage: sensitivity_table.py OUT VARIANT...")
    out, variants = argv[1], argv[2:]
    head = ["variant"] + [f"σ̄ {e}%" for e in STRAINS_PCT] + ["ε_peak (%)", "peak σ1 (MPa)", "broken at 0.714% (%)",
                                                                "rms vs paper", "rms after peak"]
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    print("| paper (Eqs. 18-19) | " + " | ".join(f"{p:.3f}" for p in PAPER) + " | 0.614 | – | ≈ 7.5 | 0 | 0 |")
    for v in variants:
        try:
            s = json.load(open(f"{out}/{v}/summary.json"))
        except FileNotFoundError:
            print(f"| {v} | (not run) |")
            continue
        print("| " + " | ".join(row(v, s)) + " |")


if __name__ == "__main__":
    main(sys.argv)
