#!/usr/bin/env bash
# End-to-end checks of sedrock-diagenesis: a good run writes every output and a complete
# summary.json; bad input exits nonzero with a message naming the field and leaves no image.
# usage: diagenesis_app_test.sh APP PACKGEN WORKDIR
set -u
app=$1; packgen=$2; work=$3
rm -rf "$work"; mkdir -p "$work"; cd "$work"
fail=0
L=$("$packgen" pack.csv 60 0.714 5 0.5e-3) || { echo "pack generation failed"; exit 1; }
R="0,$L,0,$L,0,$L"

"$app" --pack pack.csv --region "$R" --voxel 10e-6 --xi 1 --zeta 1 --target-porosity 0.18 \
  --clay-lining 0.01 --clay-filling 0.005 --seed 3 --out good 2> good.err || { echo "good run failed"; cat good.err; fail=1; }
python3 - <<'PY' || fail=1
import json, os
s = json.load(open("good/summary.json"))
need = ["porosity_before", "porosity_after", "cement_fraction", "clay_fraction", "connected_porosity",
        "specific_surface_per_m", "kappa", "xi", "zeta", "region_m", "voxel_size_m", "wall_seconds", "seed", "version"]
missing = [k for k in need if k not in s]
assert not missing, missing
assert len(s["region_m"]) == 6 and set(s["connected_porosity"]) == {"x", "y", "z"}
for k in ["porosity_before", "porosity_after", "cement_fraction", "clay_fraction"]:
    assert 0 <= s[k] <= 1, k
# Loose. 0.002 is borrowed from CementUnit.SolvedKappaHitsTargetAndUnreachableTargetsAreErrors, where
# it is ~2.7x the largest tie step (266 voxels) of two spheres centred on voxel corners. Here, a random
# pack (side ~0.73 mm, ~3.8e5 voxels of 10 um, one voxel 2.6e-6) rarely has equal kappa_c, so cement
# overshoots by ~1 voxel, the ceil() of the count adds <= 1 and each clay amount is rounded to a voxel:
# |error| <~ 3 voxels ~ 1e-5. 0.002 (~770 voxels) only catches a wrong target, e.g. clay not added.
assert abs(s["porosity_after"] - 0.18) < 0.002, s["porosity_after"]
# Clay amounts are exact to a voxel (ClayUnit.ExactAmountsOnlyInPoreAndSeeded): 0.001 is loose.
assert abs(s["clay_fraction"] - 0.015) < 0.001, s["clay_fraction"]
for f in s["files"]:
    assert os.path.getsize(os.path.join("good", f)) > 0, f
assert not [f for f in os.listdir("good") if f.endswith(".tmp")]
print("good run ok:", s["porosity_before"], "->", s["porosity_after"], "kappa", s["kappa"])
PY

# A config file with an unknown key, and a good one.
printf 'pack = "pack.csv"\nvoxel_m = 10e-6\nregion_m = [0, %s, 0, %s, 0, %s]\nkapa = 0.4\n' "$L" "$L" "$L" > typo.toml
printf 'pack = "pack.csv"\nvoxel_m = 10e-6\nregion_m = [0, %s, 0, %s, 0, %s]\nkappa = 0.4\n[outputs]\ntiff = false\nvdb = false\n' "$L" "$L" "$L" > ok.toml
"$app" --config ok.toml --out cfg 2> cfg.err || { echo "config run failed"; cat cfg.err; fail=1; }

printf 'id,x,y,z,r\n1,0.001,0.001,0.001,abc\n' > bad.csv
expect_error() {  # name, pattern, args...
  local name=$1 pattern=$2; shift 2
  "$app" "$@" --out "bad_$name" 2> "bad_$name.err"
  local rc=$?
  if [ $rc -eq 0 ]; then echo "FAIL $name: exit 0"; fail=1; return; fi
  if ! grep -qi -- "$pattern" "bad_$name.err"; then echo "FAIL $name: message lacks '$pattern':"; cat "bad_$name.err"; fail=1; fi
  if ls "bad_$name" 2>/dev/null | grep -qE 'labels|summary'; then echo "FAIL $name: left outputs"; fail=1; fi
  echo "ok $name (rc $rc): $(head -c 160 "bad_$name.err")"
}
expect_error nan_xi xi --pack pack.csv --region "$R" --voxel 10e-6 --xi nan
expect_error text_zeta zeta --pack pack.csv --region "$R" --voxel 10e-6 --zeta 1.5abc
expect_error outside region --pack pack.csv --region "0,0.01,0,$L,0,$L" --voxel 10e-6
expect_error empty region --pack pack.csv --region "0,0,0,$L,0,$L" --voxel 10e-6
expect_error too_many "2^31" --pack pack.csv --region "$R" --voxel 1e-7
expect_error unreachable target_porosity --pack pack.csv --region "$R" --voxel 10e-6 --target-porosity 0.9
expect_error bad_pack "bad.csv" --pack bad.csv --region "$R" --voxel 10e-6
expect_error no_pack pack --region "$R" --voxel 10e-6
expect_error unknown_key kapa --config typo.toml
expect_error clay_nan clay --pack pack.csv --region "$R" --voxel 10e-6 --clay-lining nan
expect_error region_count region --pack pack.csv --region "0,1,2" --voxel 10e-6
# A key renamed with its unit is refused with the new name.
printf 'pack = "pack.csv"\nvoxel = 10e-6\n' > old_key.toml
expect_error old_key voxel_m --config old_key.toml
printf 'pack = "pack.csv"\nkappa = 0.4\ntarget_porosity = 0.2\n' > both.toml
expect_error kappa_and_target target_porosity --config both.toml
exit $fail
