"""Label images: TIFF round trips, zero-copy reads, and the measures against closed forms."""
import numpy as np
import pytest

import sedrock


def test_round_trip_with_scale_and_origin(tmp_path):
    rng = np.random.default_rng(1)
    labels = rng.integers(0, 4, size=(5, 6, 7), dtype=np.uint8)  # [z, y, x]
    sedrock.write_labels(tmp_path / "l.tif", labels, 2.5e-6, origin_m=(1e-3, 2e-3, -3e-3))
    back, h, origin = sedrock.read_labels(tmp_path / "l.tif")
    assert back.dtype == np.uint8 and back.shape == (5, 6, 7)
    np.testing.assert_array_equal(back, labels)
    assert h == pytest.approx(2.5e-6, rel=1e-12)
    assert origin == pytest.approx((1e-3, 2e-3, -3e-3), rel=1e-12)
    # The array owns the C++ buffer (no copy was made): NumPy does not own its data.
    assert not back.flags.owndata and back.base is not None


def test_axes_are_z_y_x(tmp_path):
    labels = np.zeros((2, 3, 4), dtype=np.uint8)
    labels[1, 2, 3] = 1  # z = 1, y = 2, x = 3
    sedrock.write_labels(tmp_path / "l.tif", labels, 1e-6)
    # Page z = 1 of the TIFF holds the grain voxel at column x = 3, row y = 2: the profile along z
    # sees it in slice 1 only, the profile along x in column 3 only.
    np.testing.assert_allclose(sedrock.porosity_profile(labels, "z"), [1.0, 1 - 1 / 12])
    np.testing.assert_allclose(sedrock.porosity_profile(labels, "x"), [1, 1, 1, 1 - 1 / 6])
    back, _, _ = sedrock.read_labels(tmp_path / "l.tif")
    assert back[1, 2, 3] == 1 and back.sum() == 1


@pytest.mark.parametrize(
    "labels, h, message",
    [
        (np.full((2, 2, 2), 4, dtype=np.uint8), 1e-6, "label"),
        (np.zeros((2, 2, 2), dtype=np.float32), 1e-6, "'labels' must be an integer array"),
        (np.zeros((2, 2), dtype=np.uint8), 1e-6, "'labels' must be a 3D array"),
        (np.zeros((2, 2, 2), dtype=np.uint8), 0.0, "'voxel_size_m' must be finite and > 0"),
        (np.zeros((2, 2, 2), dtype=np.uint8), float("nan"), "'voxel_size_m' must be finite and > 0"),
    ],
)
def test_bad_images_are_refused(tmp_path, labels, h, message):
    with pytest.raises(sedrock.InputError, match=message):
        sedrock.write_labels(tmp_path / "l.tif", labels, h)
    assert not (tmp_path / "l.tif").exists()


def test_truncated_tiff_names_the_file(tmp_path):
    sedrock.write_labels(tmp_path / "l.tif", np.ones((4, 8, 8), dtype=np.uint8), 1e-6)
    data = (tmp_path / "l.tif").read_bytes()
    (tmp_path / "cut.tif").write_bytes(data[: len(data) // 2])
    with pytest.raises(sedrock.InputError, match="cut.tif"):
        sedrock.read_labels(tmp_path / "cut.tif")


def test_measures_against_closed_forms():
    # A 10^3 volume of pore with a solid 4 x 4 x 4 cube in its middle.
    labels = np.zeros((10, 10, 10), dtype=np.uint8)
    labels[3:7, 3:7, 3:7] = 1
    assert sedrock.porosity(labels) == pytest.approx(1 - 64 / 1000, abs=1e-15)
    assert sedrock.label_fraction(labels, "grain") == pytest.approx(0.064, abs=1e-15)
    # Its surface: 6 faces of 16 voxel faces, h = 1e-5 m, with the 2/3 staircase factor, per bulk volume.
    h = 1e-5
    assert sedrock.specific_surface(labels, h) == pytest.approx(2 / 3 * 96 * h**2 / (1000 * h**3), rel=1e-12)
    # The pore around the cube is connected from face to face: all of it counts.
    assert sedrock.connected_porosity(labels, "z") == pytest.approx(0.936, abs=1e-15)
    # A closed pore (a cavity in solid) does not.
    shell = np.ones((6, 6, 6), dtype=np.uint8)
    shell[2:4, 2:4, 2:4] = 0
    assert sedrock.porosity(shell) == pytest.approx(8 / 216) and sedrock.connected_porosity(shell, "x") == 0.0
    # S2 of the pore at lag 0 is the porosity; along x of alternating slabs (period 2) it is 0 at odd lags.
    slabs = np.zeros((4, 4, 8), dtype=np.uint8)
    slabs[:, :, 1::2] = 1
    s2 = sedrock.two_point_correlation(slabs, 1e-6, phase="pore", max_lag=3)
    np.testing.assert_allclose(s2["along_x"], [0.5, 0.0, 0.5, 0.0], atol=1e-12)
    np.testing.assert_allclose(s2["along_y"], [0.5] * 4, atol=1e-12)
    assert s2["r_m"][1] == pytest.approx(1e-6)
    with pytest.raises(sedrock.InputError, match="'axis' must be 'x', 'y' or 'z'"):
        sedrock.connected_porosity(labels, "w")
