"""Packs: round trips through the C++ reader and writer, and the checks every pack reader makes."""
import numpy as np
import pytest

import sedrock


def test_version_and_error_type(project_version):
    assert sedrock.__version__ == project_version
    assert issubclass(sedrock.InputError, ValueError)


def small_pack():
    rng = np.random.default_rng(3)
    n = 50
    pos = np.column_stack([rng.uniform(0.1e-3, 1.9e-3, n), rng.uniform(0.1e-3, 1.9e-3, n), rng.uniform(0.1e-3, 2.9e-3, n)])
    return sedrock.Pack(ids=np.arange(10, 10 + n, dtype=np.int64), positions=pos, radii=rng.uniform(50e-6, 80e-6, n),
                        box=(0.0, 2e-3, 0.0, 2e-3, 0.0, 3e-3), periodic=(True, False, False), dimension=3, seed=42)


def test_round_trip_is_exact(tmp_path):
    p = small_pack()
    sedrock.write_pack(tmp_path / "pack.csv", p, comment="from pytest")
    q = sedrock.read_pack(tmp_path / "pack.csv")
    assert q.ids.dtype == np.int64 and q.positions.shape == (50, 3) and q.radii.dtype == np.float64
    np.testing.assert_array_equal(q.ids, p.ids)
    np.testing.assert_array_equal(q.positions, p.positions)  # 17 significant digits: exact
    np.testing.assert_array_equal(q.radii, p.radii)
    assert q.box == p.box and q.periodic == (True, False, False) and q.seed == 42 and q.dimension == 3
    assert len(q) == 50
    assert not list(tmp_path.glob("*.tmp"))


def test_reads_what_the_cpp_stages_write(tmp_path):
    # A 2D pack as sedrock-biaxial writes it: no z column, z = 0, a box with z0 = z1 = 0.
    (tmp_path / "disks.csv").write_text("# seed 7\n# box 0 0.01 0 0.02 0 0\nid,x,y,r\n3,0.002,0.004,0.001\n5,0.006,0.01,0.0015\n")
    p = sedrock.read_pack(tmp_path / "disks.csv")
    assert p.dimension == 2 and p.seed == 7 and p.box == (0.0, 0.01, 0.0, 0.02, 0.0, 0.0)
    np.testing.assert_array_equal(p.ids, [3, 5])
    np.testing.assert_array_equal(p.positions, [[0.002, 0.004, 0.0], [0.006, 0.01, 0.0]])
    np.testing.assert_array_equal(p.radii, [0.001, 0.0015])
    # No '# box': box is None, as the contract says.
    (tmp_path / "nobox.csv").write_text("x,y,z,r\n0.001,0.001,0.001,0.0005\n0.004,0.004,0.004,0.0005\n")
    assert sedrock.read_pack(tmp_path / "nobox.csv").box is None


@pytest.mark.parametrize(
    "change, message",
    [
        (lambda p: p.ids.__setitem__(3, p.ids[0]), "repeats the id"),
        (lambda p: p.positions.__setitem__((4, 2), 5e-3), "lies outside the '# box'"),
        (lambda p: p.radii.__setitem__(1, -1e-6), "radius 'r' must be finite and positive"),
        (lambda p: p.positions.__setitem__((2, 0), np.nan), "centre is not finite"),
        (lambda p: setattr(p, "positions", p.positions[:, :2]), "'positions' must be N x 3"),
        (lambda p: setattr(p, "ids", p.ids.astype(float)), "'ids' must be integers"),
        (lambda p: setattr(p, "box", (0, 1, 0, 1)), "'box' must hold six numbers"),
        (lambda p: setattr(p, "dimension", 4), "'dimension' must be 2 or 3"),
        (lambda p: setattr(p, "box", (0.0, -2e-3, 0.0, 2e-3, 0.0, 3e-3)), "'box' must be finite with x1 > x0"),
    ],
)
def test_bad_packs_are_refused_and_nothing_is_written(tmp_path, change, message):
    p = small_pack()
    change(p)
    with pytest.raises(sedrock.InputError, match=message.replace("(", r"\(").replace("'", "'")):
        sedrock.write_pack(tmp_path / "pack.csv", p)
    assert not (tmp_path / "pack.csv").exists()


def test_bad_files_name_the_file(tmp_path):
    (tmp_path / "cut.csv").write_text("id,x,y,z,r\n0,0.001,0.001,0.001,0.0005\n1,0.002,0.0")
    with pytest.raises(sedrock.InputError, match="cut.csv line 3"):
        sedrock.read_pack(tmp_path / "cut.csv")
    with pytest.raises(sedrock.InputError, match="cannot open pack file"):
        sedrock.read_pack(tmp_path / "missing.csv")
