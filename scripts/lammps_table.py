#!/usr/bin/python3
"""The side-by-side table of scripts/lammps-side-by-side.sh (docs/lammps.md): for each stage, sedrock
and the LAMMPS job on 1 and 2 ranks, the golden layer's porosity, the central region's, the pack's
half-density height, the steps, the wall time and the particle-steps per second per core, and the
differences from sedrock's run.
Usage: lammps_table.py DIR   (DIR holds sr-sed, sr-cmp, lmp{1,2}-{sed,cmp}-imp)"""
import json
import os
import sys


def load(d, name):
    with open(os.path.join(d, name, "summary.json")) as f:
        return json.load(f)


def row(stage, engine, s, ref, grains):
    if "lammps" in s:
        cores = s["lammps"]["ranks"]
        seconds = s["lammps"]["loop_seconds"]
    else:
        cores = s["threads"]
        seconds = s["wall_seconds"]
    height = s["pack_surface_height_m"] if stage == "sedimentation" else s["pack_height_m"]
    ref_h = ref["pack_surface_height_m"] if stage == "sedimentation" else ref["pack_height_m"]
    rate = grains * s["steps"] / seconds / cores
    d_layer = s["porosity_layer"] - ref["porosity_layer"]
    d_h = 100 * (height / ref_h - 1)
    return (f"| {stage} | {engine} | {cores} | {s['steps']} | {s['porosity_layer']:.4f} | {d_layer:+.4f} | "
            f"{s['porosity_region']:.4f} | {1e3 * height:.4f} | {d_h:+.2f}% | {seconds:.0f} | {rate:.2e} |")


def main():
    d = sys.argv[1] if len(sys.argv) > 1 else "."
    print("| stage | engine | cores | steps | porosity, golden layer | − sedrock | porosity, central region | "
          "height (mm) | − sedrock | seconds | particle-steps/s per core |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for stage, sr, lm in (("sedimentation", "sr-sed", "sed"), ("compaction", "sr-cmp", "cmp")):
        ref = load(d, sr)
        grains = ref["n_grains"]
        print(row(stage, "sedrock", ref, ref, grains))
        for np in (1, 2):
            name = f"lmp{np}-{lm}-imp"
            if os.path.exists(os.path.join(d, name, "summary.json")):
                print(row(stage, "LAMMPS", load(d, name), ref, grains))
    print()
    print("Height: the half-density surface after the sedimentation (pack_surface_height_m), the platen "
          "after the compaction (pack_height_m). Seconds: sedrock's wall time of the stage, LAMMPS's loop time.")


if __name__ == "__main__":
    main()
