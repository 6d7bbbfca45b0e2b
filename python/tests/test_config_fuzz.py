"""The config dicts of sedrock.run, fuzzed: random nested dicts of every Python type (seeded, so
every run tries the same 3,000) must raise sedrock.InputError naming a key, or TypeError for a
non-dict, and never crash, hang or create the output folder. The stage is 'compact' without a
pack, so a dict that converts cleanly still stops at its first check; the conversion
(bind_run.cpp's table_of) is what is fuzzed, the readers behind it being fuzzed through TOML text
(fuzz/fuzz_config_toml.cpp)."""
import math
import random

import pytest

import sedrock

KEYS = ["seed", "pack", "grains", "box_m", "settle", "compact", "reduction", "material", "kn_N_m",
        "output", "progress_every", "", "a.b", "x" * 300, "pack.csv", "ключ"]


def value(rng, depth):
    kind = rng.randrange(14 if depth < 20 else 10)
    if kind == 0: return rng.choice([True, False])
    if kind == 1: return rng.randrange(-2**70, 2**70)
    if kind == 2: return rng.choice([0.0, -0.0, 1e308, -1e-320, math.nan, math.inf, -math.inf, rng.random()])
    if kind == 3: return "".join(rng.choice("ab\x00\n\"'\\é") for _ in range(rng.randrange(8)))
    if kind == 4: return None
    if kind == 5: return b"bytes"
    if kind == 6: return [value(rng, depth + 1) for _ in range(rng.randrange(4))]
    if kind == 7: return (1, 2.5, "x")
    if kind == 8: return {1, 2}
    if kind == 9: return object()
    return dict_of(rng, depth + 1)


def dict_of(rng, depth):
    d = {}
    for _ in range(rng.randrange(5)):
        key = rng.choice(KEYS) if rng.random() < 0.9 else rng.choice([1, 2.5, None, (1,)])
        d[key] = value(rng, depth)
    return d


def test_random_config_dicts_are_refused_cleanly(tmp_path):
    rng = random.Random(20261223)
    out = tmp_path / "out"
    for _ in range(3000):
        with pytest.raises(sedrock.InputError):
            sedrock.run("compact", dict_of(rng, 0), out)
    assert not out.exists()


def test_sections_nested_too_deep_are_refused():
    d = {}
    for _ in range(40):
        d = {"s": d}
    with pytest.raises(sedrock.InputError, match="nest more than 16 deep"):
        sedrock.run("compact", d, "/nonexistent/out")
    with pytest.raises(sedrock.InputError, match="'config' must be a dict"):
        sedrock.run("compact", [("seed", 1)], "/nonexistent/out")
