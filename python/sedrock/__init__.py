"""sedrock from Python: packs, label images, pore-space measures and crack box counting.

The same C++ code as sedrock's apps (the dem and voxel libraries), on NumPy arrays. Units are SI
(metres); a label image is a uint8 array indexed ``[z, y, x]`` with 0 pore, 1 grain, 2 cement and
3 clay, as in sedrock's TIFFs. Bad input raises :class:`InputError` (a ``ValueError``) whose
message names the field or the file.

Copies: :func:`read_labels` hands the C++ buffer to NumPy without a copy; :func:`write_labels` and
the measures copy the array once (one byte a voxel); packs are copied both ways (the C++ pack is an
array of grain structs, Python's one array per field).
"""
from __future__ import annotations

import json
import os
from dataclasses import dataclass
from typing import Callable, Optional, Sequence, Tuple

import numpy as np

# OpenMP threads that wait spin for a few microseconds, not libgomp's default hundreds (the apps
# set the same; docs/reliability.md, "Shared cores"). Read once, when libgomp loads with the
# extension below; a user's own setting wins.
if "GOMP_SPINCOUNT" not in os.environ and "OMP_WAIT_POLICY" not in os.environ:
    os.environ["GOMP_SPINCOUNT"] = "2000"

from . import _sedrock  # noqa: E402
from ._sedrock import InputError, __version__  # noqa: E402

__all__ = [
    "__version__",
    "InputError",
    "Pack",
    "read_pack",
    "write_pack",
    "read_labels",
    "write_labels",
    "porosity",
    "label_fraction",
    "porosity_profile",
    "connected_porosity",
    "specific_surface",
    "two_point_correlation",
    "box_sizes",
    "box_count_segments",
    "box_count_discs",
    "box_count_points",
    "fit_box_counting",
    "run",
]

STAGES = ("sediment", "compact", "diagenesis", "flow", "biaxial", "cracks", "calibrate", "reconstruct")

_LABELS = {"pore": 0, "grain": 1, "cement": 2, "clay": 3}


@dataclass
class Pack:
    """A grain pack (docs/file-formats.md, pack.csv), SI units.

    ids: int64 (N,); positions: float64 (N, 3), metres (z = 0 in 2D); radii: float64 (N,), metres;
    box: (x0, x1, y0, y1, z0, z1) in metres, or None when the file has no ``# box`` line;
    periodic: which of x, y, z are periodic (the box is the period); dimension: 2 (disks) or 3;
    seed: the seed that made the pack, or None.
    """

    ids: np.ndarray
    positions: np.ndarray
    radii: np.ndarray
    box: Optional[Tuple[float, float, float, float, float, float]] = None
    periodic: Tuple[bool, bool, bool] = (False, False, False)
    dimension: int = 3
    seed: Optional[int] = None

    def __len__(self) -> int:
        return int(np.asarray(self.radii).shape[0])


def read_pack(path) -> Pack:
    """Read a pack CSV with every check sedrock's stages make (unique ids, centres in the box, ...)."""
    d = _sedrock._read_pack(str(path))
    return Pack(
        ids=d["ids"],
        positions=d["positions"],
        radii=d["radii"],
        box=d["box"],
        periodic=tuple(d["periodic"]),
        dimension=d["dimension"],
        seed=d["seed"],
    )


def _float_array(value, name: str, ndim: int) -> np.ndarray:
    a = np.asarray(value)
    if a.dtype.kind not in "fiu":
        raise InputError(f"'{name}' must hold numbers, got dtype {a.dtype}")
    a = np.ascontiguousarray(a, dtype=np.float64)
    if a.ndim != ndim:
        raise InputError(f"'{name}' must be a {ndim}D array, got {a.ndim}D")
    return a


def write_pack(path, pack: Pack, comment: str = "") -> None:
    """Write `pack` as a pack CSV (atomically: to a temporary name, then renamed).

    The pack gets the checks a pack file gets when it is read (finite centres and radii, unique
    ids, every centre inside the box, ...); nothing is written if one fails.
    """
    ids = np.asarray(pack.ids)
    if ids.dtype.kind not in "iu":
        raise InputError(f"'ids' must be integers, got dtype {ids.dtype}")
    if ids.dtype.kind == "u" and ids.size and ids.max() > np.iinfo(np.int64).max:
        raise InputError("'ids' must fit in int64")
    ids = np.ascontiguousarray(ids, dtype=np.int64)
    positions = _float_array(pack.positions, "positions", 2)
    radii = _float_array(pack.radii, "radii", 1)
    box = None if pack.box is None else [float(v) for v in pack.box]
    if box is not None and len(box) != 6:
        raise InputError("'box' must hold six numbers x0 x1 y0 y1 z0 z1 (or be None)")
    periodic = [bool(p) for p in pack.periodic]
    if len(periodic) != 3:
        raise InputError("'periodic' must hold three booleans (x, y, z)")
    if pack.dimension not in (2, 3):
        raise InputError(f"'dimension' must be 2 or 3, got {pack.dimension}")
    seed = None if pack.seed is None else int(pack.seed)
    _sedrock._write_pack(str(path), ids, positions, radii, box, periodic, int(pack.dimension), seed, comment)


def read_labels(path):
    """Read a sedrock label TIFF: ``(labels, voxel_size_m, origin_m)``.

    labels: uint8 array indexed [z, y, x] (0 pore, 1 grain, 2 cement, 3 clay; any other value is
    an error); voxel_size_m: the voxel edge in metres (0 when the file gives none); origin_m: the
    lower corner of voxel (0, 0, 0) in metres, (x, y, z).
    """
    return _sedrock._read_labels(str(path))


def _labels(labels) -> np.ndarray:
    a = np.asarray(labels)
    if a.dtype != np.uint8:
        if a.dtype.kind not in "iub":
            raise InputError(f"'labels' must be an integer array (uint8), got dtype {a.dtype}")
        if a.size and (a.min() < 0 or a.max() > 3):
            raise InputError("'labels' must hold 0 (pore), 1 (grain), 2 (cement) or 3 (clay) only")
        a = a.astype(np.uint8)
    return np.ascontiguousarray(a)


def write_labels(path, labels, voxel_size_m: float, origin_m: Sequence[float] = (0.0, 0.0, 0.0)) -> None:
    """Write a label array (uint8, [z, y, x]) as a multi-page TIFF with its scale (ImageJ's and
    sedrock's), atomically. voxel_size_m: the voxel edge (m); origin_m: lower corner (x, y, z) in m."""
    origin = [float(v) for v in origin_m]
    if len(origin) != 3:
        raise InputError("'origin_m' must hold three numbers (x, y, z)")
    _sedrock._write_labels(str(path), _labels(labels), float(voxel_size_m), origin)


def _phase(phase) -> int:
    if isinstance(phase, str):
        if phase not in _LABELS:
            raise InputError(f"'phase' must be one of {sorted(_LABELS)}, got '{phase}'")
        return _LABELS[phase]
    return int(phase)


def porosity(labels) -> float:
    """Fraction of pore voxels (label 0)."""
    return _sedrock._porosity(_labels(labels))


def label_fraction(labels, label) -> float:
    """Fraction of voxels with `label` (0..3 or 'pore', 'grain', 'cement', 'clay')."""
    return _sedrock._label_fraction(_labels(labels), _phase(label))


def porosity_profile(labels, axis: str = "z") -> np.ndarray:
    """Porosity of each slice normal to `axis` ('x', 'y' or 'z')."""
    return np.asarray(_sedrock._porosity_profile(_labels(labels), axis))


def connected_porosity(labels, axis: str = "z") -> float:
    """Fraction of the bulk volume in pore voxels connected (6-connectivity) to both faces normal to `axis`."""
    return _sedrock._connected_porosity(_labels(labels), axis)


def specific_surface(labels, voxel_size_m: float) -> float:
    """Pore–solid surface per bulk volume (1/m), the voxel faces' area times 2/3 (the staircase
    correction of an isotropic surface)."""
    return _sedrock._specific_surface(_labels(labels), float(voxel_size_m))


def two_point_correlation(labels, voxel_size_m: float, phase="pore", max_lag: Optional[int] = None) -> dict:
    """S2 of a phase (FFT on a zero-padded image, no periodic wrap): a dict with 'r_m' and 's2'
    (radial), and 'along_x', 'along_y', 'along_z' (S2 at lags 0..max_lag voxels along each axis).
    max_lag: voxels (default half the smallest extent)."""
    return _sedrock._two_point(_labels(labels), _phase(phase), -1 if max_lag is None else int(max_lag), float(voxel_size_m))


def box_sizes(a_max_m: float, a_min_m: float, factor: float = 2.0) -> np.ndarray:
    """The geometric series a_max, a_max/factor, ... down to the last size >= a_min (m)."""
    return np.asarray(_sedrock._geometric_box_sizes(float(a_max_m), float(a_min_m), float(factor)))


def box_count_segments(segments, specimen, box_sizes_m, offsets: int = 4, statistic: str = "minimum") -> dict:
    """N(a) of 2D cracks as segments, an (N, 4) array of (ax, ay, bx, by) in metres, in the
    rectangle specimen = (x0, x1, y0, y1). For each size the grid is shifted by `offsets` per axis
    and the 'minimum' (or 'mean') count kept. Returns 'box_size_m', 'count' and 'grid_boxes'."""
    return _sedrock._box_count_segments(_float_array(segments, "segments", 2), [float(v) for v in specimen],
                                        [float(a) for a in box_sizes_m], int(offsets), statistic)


def box_count_discs(centres, normals, radii, specimen, box_sizes_m, offsets: int = 4, statistic: str = "minimum") -> dict:
    """N(a) of 3D cracks as discs (centres (N, 3), unit normals (N, 3), radii (N,), metres) in the
    box specimen = (x0, x1, y0, y1, z0, z1); as box_count_segments."""
    return _sedrock._box_count_discs(_float_array(centres, "centres", 2), _float_array(normals, "normals", 2),
                                     _float_array(radii, "radii", 1), [float(v) for v in specimen],
                                     [float(a) for a in box_sizes_m], int(offsets), statistic)


def box_count_points(points, specimen, box_sizes_m, offsets: int = 4, statistic: str = "minimum") -> dict:
    """N(a) of crack centres, an (N, 2) or (N, 3) array (m), in specimen (4 or 6 numbers)."""
    return _sedrock._box_count_points(_float_array(points, "points", 2), [float(v) for v in specimen],
                                      [float(a) for a in box_sizes_m], int(offsets), statistic)


def fit_box_counting(box_sizes_m, counts) -> dict:
    """D, the slope of ln N against ln(1/a), over all the sizes given, with its standard error, R²
    and the local slopes between neighbouring sizes (report D over the range where they are flat)."""
    return _sedrock._fit_box_counting([float(a) for a in box_sizes_m], [float(c) for c in counts])


def run(stage: str, config: Optional[dict] = None, out=None, threads: Optional[int] = None,
        progress: Optional[Callable] = None) -> dict:
    """Run one of the apps' stages with the apps' own code; returns its summary as a dict.

    stage: 'sediment', 'compact', 'diagenesis', 'flow', 'biaxial', 'cracks', 'calibrate' or
    'reconstruct' (the apps sedrock-sediment, -compact, -diagenesis, -flow, -biaxial, -cracks,
    -calibrate and -reconstruct, the whole chain with its config's sections; the
    biaxial test is the triaxial one with ``{"dimension": 3}``, and it makes its own specimen; the
    crack analysis reads ``{"cracks": "cracks.csv", "stress_strain": "stress_strain.csv"}``; the
    calibration its targets from ``{"calibrate": {"target_e_pa": ..., "target_peak_pa": ...}}`` and
    the compression test's keys beside them). config: a dict with the keys of the stage's TOML config
    (docs/config-reference.md), sections as nested dicts, e.g. ``{"seed": 3, "pack": {"grains":
    500}}``; the input file is a key (compact: ``{"compact": {"pack": "pack.csv"}}``, diagenesis:
    ``"pack"``, flow: ``{"flow": {"image": ...}}``). out: the output folder, as the app's --out (the
    same files, the same manifest). threads: the app's --threads. progress: called as
    ``progress(step, figure_of_merit, seconds_left_or_None)`` at the DEM stages' progress reports
    (``output.progress_every`` steps). The GIL is released while the stage runs; Ctrl-C (or an
    exception in `progress`) stops it at the next report and is raised here.
    """
    if stage not in STAGES:
        raise InputError(f"'stage': '{stage}' is not one of {', '.join(STAGES)}")
    if out is None:
        raise InputError("'out' is required: the output folder")
    if config is None:
        config = {}
    if not isinstance(config, dict):
        raise InputError("'config' must be a dict (sections as nested dicts)")
    if progress is not None and not callable(progress):
        raise InputError("'progress' must be callable(step, figure, seconds_left)")
    _sedrock._run(stage, config, os.fspath(out), None if threads is None else int(threads), progress)
    # The summary as the stage wrote it (with the version and everything write_summary adds).
    with open(os.path.join(os.fspath(out), "summary.json"), encoding="utf-8") as f:
        return json.load(f)
