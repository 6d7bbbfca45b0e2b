"""sedrock.run: the apps' stages from Python, with the apps' own code and files."""
import json
import os
import signal
import subprocess
import threading

import numpy as np
import pytest

import sedrock

SMALL = {
    "seed": 11,
    "pack": {"grains": 150, "box_m": [0, 1.4e-3, 0, 1.4e-3, 0, 6e-3]},
    "settle": {"max_steps": 3000},
    "output": {"progress_every": 500, "checkpoint_every": 1000},
}

TOML = """seed = 11
[pack]
grains = 150
box_m = [0, 1.4e-3, 0, 1.4e-3, 0, 6e-3]
[settle]
max_steps = 3000
[output]
progress_every = 500
checkpoint_every = 1000
"""


def run_app_on(exe_variable, toml_text, tmp_path):
    """The app (its path in the environment variable) on `toml_text` into tmp_path/app, one thread;
    returns its summary."""
    (tmp_path / "app.toml").write_text(toml_text)
    subprocess.run([os.environ[exe_variable], "--config", str(tmp_path / "app.toml"), "--out", str(tmp_path / "app"),
                    "--threads", "1"], check=True, capture_output=True)
    return json.loads((tmp_path / "app" / "summary.json").read_text())


def assert_same_files(tmp_path, files):
    """Each file is the same, byte for byte, in tmp_path/py (Python's run) and tmp_path/app."""
    for f in files:
        assert (tmp_path / "py" / f).read_bytes() == (tmp_path / "app" / f).read_bytes(), f


def assert_same_summary(s, app, but):
    """Every key of the two summaries holds the same value, but for the keys in `but`."""
    for key in set(app) | set(s):
        if key not in but:
            assert s.get(key) == app.get(key), key


def test_sedimentation_equals_the_apps(tmp_path):
    reports = []
    s = sedrock.run("sediment", SMALL, tmp_path / "py", threads=1, progress=lambda *r: reports.append(r))
    app = run_app_on("SEDROCK_SEDIMENT_EXE", TOML, tmp_path)
    # The same grains to the last bit, the same summary but for the clock and the config's name.
    assert_same_files(tmp_path, ["pack.csv"])
    assert s == json.loads((tmp_path / "py" / "summary.json").read_text())
    assert_same_summary(s, app, but=("wall_seconds", "config"))
    assert s["config"]["file"] == "(config dict)"
    assert {k: v for k, v in s["config"].items() if k != "file"} == {k: v for k, v in app["config"].items() if k != "file"}
    assert s["seed"] == 11 and s["version"] == sedrock.__version__
    # The folder is the app's: its manifest names the app and lists the files.
    manifest = json.loads((tmp_path / "py" / ".sedrock-run.json").read_text())
    assert manifest["writer"] == "sedrock-sediment" and manifest["complete"] and "pack.csv" in manifest["files"]
    # progress(step, figure of merit, seconds left or None) at the stage's reports.
    assert reports and all(len(r) == 3 and isinstance(r[0], int) for r in reports)


def test_a_chain_of_stages(tmp_path):
    sedrock.run("sediment", SMALL, tmp_path / "1", threads=1)
    c = sedrock.run("compact", {"compact": {"pack": str(tmp_path / "1" / "pack.csv"), "reduction": 0.05},
                                "output": {"progress_every": 0}}, tmp_path / "2", threads=1)
    assert c["app"] == "sedrock-compact"
    p = sedrock.read_pack(tmp_path / "2" / "pack.csv")
    d = sedrock.run("diagenesis", {"pack": str(tmp_path / "2" / "pack.csv"), "voxel_m": 10e-6,
                                   "region_m": [0.5e-3, 0.9e-3, 0.5e-3, 0.9e-3, 0.2e-3, 0.6e-3], "kappa": 0.0},
                    tmp_path / "3", threads=1)
    labels, h, origin = sedrock.read_labels(tmp_path / "3" / "labels.tif")
    assert labels.shape == (40, 40, 40) and h == pytest.approx(10e-6)
    # The stage's porosity is the module's measure of its image.
    assert d["porosity_after"] == pytest.approx(sedrock.porosity(labels), abs=1e-12)
    assert d["connected_porosity"]["z"] == pytest.approx(sedrock.connected_porosity(labels, "z"), abs=1e-12)
    assert len(p) == 150


BIAXIAL = {"seed": 5, "specimen": {"scale": 0.15}, "test": {"strain_rate_per_s": 4.0, "max_strain": 0.004},
           "output": {"progress_every": 2000}}
BIAXIAL_TOML = """seed = 5
[specimen]
scale = 0.15
[test]
strain_rate_per_s = 4.0
max_strain = 0.004
[output]
progress_every = 2000
"""


def test_a_compression_test_equals_the_apps(tmp_path):
    # A 6 x 9 mm specimen of about 270 disks loaded to 0.4% (7 s): the same curve to the last bit
    # and the same summary as sedrock-biaxial on the same config, but for the clock and the name.
    s = sedrock.run("biaxial", BIAXIAL, tmp_path / "py", threads=1)
    app = run_app_on("SEDROCK_BIAXIAL_EXE", BIAXIAL_TOML, tmp_path)
    assert_same_files(tmp_path, ("stress_strain.csv", "specimen.csv", "bonds.csv"))
    assert_same_summary(s, app, but=("wall_seconds", "config"))
    assert {k: v for k, v in s["config"].items() if k != "file"} == {k: v for k, v in app["config"].items() if k != "file"}
    assert s["app"] == "sedrock-biaxial" and s["youngs_modulus_pa"] > 0
    manifest = json.loads((tmp_path / "py" / ".sedrock-run.json").read_text())
    assert manifest["writer"] == "sedrock-biaxial" and manifest["complete"]


CHAIN = {"seed": 11, "pack": {"grains": 150, "box_m": [0, 1.4e-3, 0, 1.4e-3, 0, 6e-3]}, "settle": {"max_steps": 3000},
         "compact": {"reduction": 0.05},
         "diagenesis": {"region_m": [0.5e-3, 0.9e-3, 0.5e-3, 0.9e-3, 0.2e-3, 0.6e-3], "voxel_m": 1.0e-5, "kappa": 0.1},
         "output": {"progress_every": 0}}
CHAIN_TOML = """seed = 11
[pack]
grains = 150
box_m = [0, 1.4e-3, 0, 1.4e-3, 0, 6e-3]
[settle]
max_steps = 3000
[compact]
reduction = 0.05
[diagenesis]
region_m = [0.5e-3, 0.9e-3, 0.5e-3, 0.9e-3, 0.2e-3, 0.6e-3]
voxel_m = 1.0e-5
kappa = 0.1
[output]
progress_every = 0
"""


def test_the_chain_equals_the_apps(tmp_path):
    # sedrock-reconstruct's three stages on 150 grains (a second): the same packs and image to the
    # byte and the same chain summary as the app on the same config, but for the clocks and the name.
    s = sedrock.run("reconstruct", CHAIN, tmp_path / "py", threads=1)
    app = run_app_on("SEDROCK_RECONSTRUCT_EXE", CHAIN_TOML, tmp_path)
    assert_same_files(tmp_path, ("1-sediment/pack.csv", "2-compact/pack.csv", "3-cement/labels.tif"))
    assert_same_summary(s, app, but=("wall_seconds_stages", "wall_seconds_this_process", "stages", "config_file"))
    assert [t["porosity"] for t in s["stages"]] == [t["porosity"] for t in app["stages"]]
    assert s["config_file"] == "(config dict)" and s["app"] == "sedrock-reconstruct"
    # The run's record keeps the dict as TOML text, which a resume reads back.
    record = json.loads((tmp_path / "py" / "run.json").read_text())
    assert "grains = 150" in record["config_text"]


def test_a_crack_analysis_equals_the_apps(tmp_path):
    # The crack record of the small compression test above, loaded on to 0.8% so that bonds break,
    # analysed from Python and by sedrock-cracks with the same keys: the same tables and summary.
    cfg = json.loads(json.dumps(BIAXIAL))
    cfg["test"]["max_strain"] = 0.008
    sedrock.run("biaxial", cfg, tmp_path / "b", threads=1)
    keys = {"cracks": str(tmp_path / "b" / "cracks.csv"), "stress_strain": str(tmp_path / "b" / "stress_strain.csv"),
            "box_factor": 1.5, "box_max_m": 3e-3}
    s = sedrock.run("cracks", keys, tmp_path / "py")
    subprocess.run([os.environ["SEDROCK_CRACKS_EXE"], "--cracks", keys["cracks"], "--stress-strain",
                    keys["stress_strain"], "--box-factor", "1.5", "--box-max", "3e-3", "--out", str(tmp_path / "app")],
                   check=True, capture_output=True)
    assert_same_files(tmp_path, ("table.csv", "local_slopes.csv", "fits.csv"))
    app = json.loads((tmp_path / "app" / "summary.json").read_text())
    assert_same_summary(s, app, but=("wall_seconds",))
    assert s["app"] == "sedrock-cracks" and s["box_factor"] == 1.5
    assert s["table"] and s["n_cracks"] > 0, "the record has cracks and states to count"


@pytest.mark.parametrize(
    "stage, config, message",
    [
        ("sediment", {"settle": {"critrion": 1e-3}}, "unknown config key 'settle.critrion'"),
        ("biaxial", {"test": {"strain_rat_per_s": 1.0}}, "unknown config key 'test.strain_rat_per_s'"),
        ("biaxial", {"dimension": 4}, "'dimension' must be 2 or 3"),
        ("sediment", {"pack": {"grains": "many"}}, "'pack.grains'"),
        ("sediment", {"pack.grains": 10}, "nest sections as dicts"),
        ("sediment", {"seed": None}, "'seed': NoneType is not a config value"),
        ("sediment", {"seed": 2**70}, "'seed': the integer does not fit in 64 bits"),
        # found by test_config_fuzz.py: a huge integer inside a list escaped as a RuntimeError
        ("sediment", {"pack": {"box_m": [0, 2**70]}}, "'pack.box_m': an integer in the list does not fit in 64 bits"),
        ("compact", {}, "'compact.pack' is required"),
        ("chain", {}, "'stage': 'chain' is not one of"),
        ("reconstruct", {"diagenesis": {"zeta": "one"}}, "'diagenesis.zeta'"),
        ("reconstruct", {"compact": {"reducton": 0.1}}, "unknown config key 'compact.reducton'"),
        ("calibrate", {}, "'--target-e' (calibrate.target_e_pa) is required"),
        ("calibrate", {"calibrate": {"target_e_pa": 1e10, "target_peak_pa": 1e8, "tolerance": 0.5}},
         "'--tolerance' (calibrate.tolerance) must lie in"),
        ("calibrate", {"calibrate": {"target_e_pa": 1e10, "target_peak_pa": 1e8}, "test": {"rat": 1}},
         "unknown config key 'test.rat'"),
        ("cracks", {}, "'--cracks' (config key 'cracks') is required"),
        ("cracks", {"cracks": "x.csv", "box_factr": 2}, "unknown config key 'box_factr'"),
    ],
)
def test_bad_configs_name_the_key(tmp_path, stage, config, message):
    with pytest.raises(sedrock.InputError, match=message.replace("(", r"\(").replace(")", r"\)")):
        sedrock.run(stage, config, tmp_path / "out")


def test_an_exception_in_progress_stops_the_run_and_the_folder_is_free_again(tmp_path):
    class Enough(Exception):
        pass

    def stop(step, figure, left):
        raise Enough(step)

    with pytest.raises(Enough):
        sedrock.run("sediment", SMALL, tmp_path / "out", threads=1, progress=stop)
    manifest = json.loads((tmp_path / "out" / ".sedrock-run.json").read_text())
    assert manifest["complete"] is False
    # Released: the same process runs into the folder again.
    s = sedrock.run("sediment", SMALL, tmp_path / "out", threads=1)
    assert s["steps"] == 3000


def test_ctrl_c_stops_a_long_run(tmp_path):
    long = json.loads(json.dumps(SMALL))
    long["settle"]["max_steps"] = 10_000_000  # minutes: only Ctrl-C ends it
    long["output"]["progress_every"] = 200
    timer = threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        sedrock.run("sediment", long, tmp_path / "out", threads=1)
    timer.join()
    assert not (tmp_path / "out" / "summary.json").exists()
