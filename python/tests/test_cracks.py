"""Box counting of crack sets from Python: known dimensions and the bound on the work."""
import numpy as np
import pytest

import sedrock


def test_a_line_has_dimension_one_and_a_filled_square_two():
    sizes = sedrock.box_sizes(0.25, 0.25 / 32, 2.0)
    np.testing.assert_allclose(sizes, 0.25 / 2.0 ** np.arange(6))
    # One straight crack across the unit square along y = 0.3 (short segments end to end).
    xs = np.linspace(0, 1, 201)
    seg = np.column_stack([xs[:-1], np.full(200, 0.3), xs[1:], np.full(200, 0.3)])
    c = sedrock.box_count_segments(seg, (0, 1, 0, 1), sizes)
    # A grid of boxes of side a meets the line in 1/a boxes (the minimum over offsets removes the
    # double count on a grid line).
    np.testing.assert_allclose(c["count"], 1 / sizes, rtol=1e-12)
    fit = sedrock.fit_box_counting(c["box_size_m"], c["count"])
    assert fit["dimension"] == pytest.approx(1.0, abs=1e-9) and fit["n"] == 6
    # Points filling the square at a spacing below the smallest box: D = 2.
    g = (np.arange(128) + 0.5) / 128
    pts = np.array([(x, y) for x in g for y in g])
    d2 = sedrock.fit_box_counting(sizes, sedrock.box_count_points(pts, (0, 1, 0, 1), sizes)["count"])
    assert d2["dimension"] == pytest.approx(2.0, abs=1e-9)


def test_discs_in_a_plane_count_as_a_plane():
    # 3D cracks: discs tiling the plane z = 0.5 of the unit cube, radius covering their cell.
    g = (np.arange(16) + 0.5) / 16
    centres = np.array([(x, y, 0.5) for x in g for y in g])
    normals = np.tile([0.0, 0.0, 1.0], (len(centres), 1))
    radii = np.full(len(centres), 0.75 / 16)
    sizes = sedrock.box_sizes(0.25, 1 / 16, 2.0)
    c = sedrock.box_count_discs(centres, normals, radii, (0, 1, 0, 1, 0, 1), sizes, offsets=2)
    assert sedrock.fit_box_counting(sizes, c["count"])["dimension"] == pytest.approx(2.0, abs=0.05)


def test_work_that_would_never_end_is_refused_first():
    seg = np.array([[0.1, 0.1, 0.9, 0.9]])
    with pytest.raises(sedrock.InputError, match="'box_sizes_m': these sizes would take about"):
        sedrock.box_count_segments(seg, (0, 1, 0, 1), [1e-9])
    with pytest.raises(sedrock.InputError, match="'statistic' must be 'minimum' or 'mean'"):
        sedrock.box_count_segments(seg, (0, 1, 0, 1), [0.5], statistic="median")
    with pytest.raises(sedrock.InputError, match="'specimen' must hold 4 numbers"):
        sedrock.box_count_segments(seg, (0, 1, 0), [0.5])
    with pytest.raises(sedrock.InputError, match="midpoint|outside"):
        sedrock.box_count_segments(np.array([[2.0, 2.0, 3.0, 3.0]]), (0, 1, 0, 1), [0.5])
