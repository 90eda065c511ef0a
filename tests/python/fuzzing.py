"""Shared pieces of the fuzz tests: input strategies, the call check, counts and a hang guard.

NDACATCH_FUZZ_EXAMPLES scales the examples per target (default 25, sized for CI);
NDACATCH_FUZZ_REPORT=path writes the number of inputs tried per target as JSON.
"""

from __future__ import annotations

import faulthandler
import json
import math
import os
import warnings
from collections import Counter

import numpy as np
import pytest
from hypothesis import HealthCheck, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

EXAMPLES = int(os.environ.get("NDACATCH_FUZZ_EXAMPLES", "25"))
FUZZ = settings(max_examples=EXAMPLES, deadline=None, database=None,
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large,
                                       HealthCheck.filter_too_much])
HANG_SECONDS = 300  # one fuzz test running longer than this is a hang: dump the stacks and exit

COUNTS: Counter = Counter()
ERRORS = (ValueError, TypeError)


def write_report() -> None:
    path = os.environ.get("NDACATCH_FUZZ_REPORT")
    if not path:
        return
    old = json.loads(open(path).read()) if os.path.exists(path) else {}
    for k, v in COUNTS.items():
        old[k] = old.get(k, 0) + v
    with open(path, "w") as fh:
        json.dump(dict(sorted(old.items())), fh, indent=1)
    COUNTS.clear()


class hang_guard:
    """A C++ loop that never returns cannot be interrupted from Python: faulthandler's watchdog
    thread dumps every stack and ends the process instead, failing the run visibly."""

    def __enter__(self):
        faulthandler.dump_traceback_later(HANG_SECONDS, exit=True)

    def __exit__(self, *exc):
        faulthandler.cancel_dump_traceback_later()


@pytest.fixture(autouse=True, scope="module")
def fuzz_report():
    """Imported by each fuzz module: writes the per-target counts when the module is done."""
    yield
    write_report()


@pytest.fixture(autouse=True)
def fuzz_hang_guard():
    """Imported by each fuzz module: every test runs under the hang guard."""
    with hang_guard():
        yield


# ------------------------------------------------------------------ values
SPECIAL = [0.0, -0.0, 1.0, -1.0, 1e308, -1e308, 5e-324, 1e-300, math.nan, math.inf, -math.inf]
floats = st.floats(allow_nan=True, allow_infinity=True) | st.sampled_from(SPECIAL)
DTYPES = [np.float64, np.float32, np.float16, np.int64, np.int8, np.uint8, np.bool_, np.complex128, object, "U6"]
LAYOUTS = ["c", "fortran", "strided", "readonly"]


def layout(a: np.ndarray, kind: str) -> np.ndarray:
    """The same values as a Fortran-ordered, non-contiguous (stepped view) or read-only array."""
    if kind == "fortran":
        return np.asfortranarray(a)
    if kind == "strided" and a.ndim:
        return np.repeat(a, 2, axis=-1)[..., ::2]
    if kind == "readonly":
        a = a.copy()
        a.setflags(write=False)
    return a


@st.composite
def arrays(draw, shape=None):
    """Any array: any shape (0-3 dims, empty sides included) or `shape`, special floats, any dtype
    and layout."""
    if shape is None:
        shape = draw(hnp.array_shapes(min_dims=0, max_dims=3, min_side=0, max_side=5))
    a = draw(hnp.arrays(np.float64, shape, elements=floats))
    dtype = draw(st.sampled_from(DTYPES))
    with warnings.catch_warnings(), np.errstate(all="ignore"):
        warnings.simplefilter("ignore")
        a = a.astype(dtype)
    return layout(a, draw(st.sampled_from(LAYOUTS)))


@st.composite
def near(draw, shape, scale=1.0):
    """Mostly-valid arrays for an argument of `shape`: the right shape with ordinary, huge or
    non-finite values, or one side off by one, or one dimension more or less."""
    kind = draw(st.sampled_from(["ok", "ok", "special", "side", "ndim"]))
    shape = tuple(shape)
    if kind == "side" and shape:
        i = draw(st.integers(0, len(shape) - 1))
        shape = shape[:i] + (max(0, shape[i] + draw(st.sampled_from([-1, 1]))),) + shape[i + 1:]
    elif kind == "ndim":
        shape = shape[:-1] if shape and draw(st.booleans()) else shape + (draw(st.integers(1, 3)),)
    el = floats if kind == "special" else st.floats(-scale, scale)
    a = draw(hnp.arrays(np.float64, shape, elements=el))
    if kind != "ok" and draw(st.booleans()):
        with warnings.catch_warnings(), np.errstate(all="ignore"):
            warnings.simplefilter("ignore")
            a = a.astype(draw(st.sampled_from(DTYPES)))
    return layout(a, draw(st.sampled_from(LAYOUTS)))


def huge(shape):
    """10^6 elements (8 MB): the trailing sides of `shape` kept, the first one stretched, or flat."""
    n = 10**6
    tail = tuple(shape[1:])
    k = max(1, int(np.prod(tail))) if tail else 1
    return st.sampled_from([np.zeros((n // k,) + tail), np.ones(n), np.zeros((1000, 1000))])


class Opaque:
    """An object that is no number and no array."""

    def __repr__(self):
        return "Opaque()"


JUNK = st.sampled_from([None, "abc", "", b"\x00\xff", {}, {"a": 1}, [], [[1, 2], [3]], [None, 1], 3 + 4j, True,
                        Opaque(), math.nan, math.inf, 1e308, -1, 0, 2**70, -(2**70), slice(1), (1, "x")])


def array_arg(shape, scale=1.0):
    """What to pass for an array argument of `shape`."""
    return st.one_of(near(shape, scale), near(shape, scale), arrays(), JUNK, huge(shape))


number = st.one_of(floats, st.integers(-(2**70), 2**70), JUNK, arrays(shape=(1,)))
integer = st.one_of(st.integers(-(2**40), 2**40), st.integers(-5, 5), JUNK, floats)
name = st.one_of(st.text(max_size=12), st.integers(-3, 20), JUNK)


# ------------------------------------------------------------------ checks
def finite(x, path="result"):
    """Every number reachable in x (arrays, floats, sequences, dicts) is finite."""
    if isinstance(x, np.ndarray):
        if x.dtype.kind in "fc":
            assert np.all(np.isfinite(x)), f"{path} has NaN/inf: {x}"
    elif isinstance(x, float):
        assert math.isfinite(x), f"{path} = {x}"
    elif isinstance(x, (list, tuple)):
        for i, v in enumerate(x):
            finite(v, f"{path}[{i}]")
    elif isinstance(x, dict):
        for k, v in x.items():
            finite(v, f"{path}[{k!r}]")


def call(target, fn, kwargs, ok=finite, errors=ERRORS, names=()):
    """Call fn(**kwargs): it returns a value `ok` accepts, or raises one of `errors` with a message
    that names one of `names` (the arguments that were changed, or their aliases)."""
    COUNTS[target] += 1
    try:
        with np.errstate(all="ignore"):
            r = fn(**kwargs)
    except errors as err:
        msg = str(err)
        assert msg.strip(), f"{target}: {type(err).__name__} without a message"
        if names:
            assert any(n.lower() in msg.lower() for n in names), f"{target}: {msg!r} names none of {names}"
        return None
    ok(r)
    return r


def mutate(data, valid: dict, strategies: dict, aliases: dict | None = None, max_changed: int = 2):
    """A copy of the valid keyword arguments with one (or up to max_changed) replaced by drawn
    values; returns (kwargs, names the error message may use)."""
    keys = sorted(strategies)
    changed = data.draw(st.lists(st.sampled_from(keys), min_size=1, max_size=max_changed, unique=True),
                        label="changed")
    kw = dict(valid)
    names = []
    for k in changed:
        kw[k] = data.draw(strategies[k], label=k)
        names += [k, *(aliases or {}).get(k, [])]
    # pybind11's own conversion errors list the whole signature, which names every argument.
    names.append("incompatible function arguments")
    return kw, tuple(names)
