"""Fuzz of the argument conversion: random types and values at every argument of contact(), audit() and
run(), with a fixed seed. Every call either returns or raises ValueError, TypeError, ArithmeticError or
OSError (MemoryError for a run whose frames would not fit in memory); anything else, or a crash of the interpreter (which fails this ctest), is a bug."""
import math
import random

import mpmath
import numpy as np
import pytest

import shockchain

ALLOWED = (ValueError, TypeError, ArithmeticError, OSError, MemoryError)


def value(rng, depth=0):
    """A random Python value of many kinds, sensible and not."""
    kinds = [
        lambda: rng.uniform(-1e-5, 1e-5), lambda: rng.choice([0.0, -0.0, math.inf, -math.inf, math.nan, 1e308, 5e-324]),
        lambda: rng.randint(-10**30, 10**30), lambda: rng.choice([True, False, None]),
        lambda: rng.choice(["1e-7", "abc", "", " 2e-7 ", "1e999", "nan", "0x10", "1,2", "on", "off", "double", "float128",
                            "particle-particle", "net_force", "-1", "\x00", "é", "1e-7,2e-7,"]),
        lambda: np.float32(rng.random() * 1e-6), lambda: np.longdouble(rng.random()) * np.longdouble("1e-6"),
        lambda: np.int64(rng.randint(-5, 5)), lambda: np.bool_(rng.random() < 0.5),
        lambda: mpmath.mpf(rng.random()) * mpmath.mpf("1e-6"), lambda: rng.choice([mpmath.inf, mpmath.nan]),
        lambda: b"1e-7", lambda: object(), lambda: 1j, lambda: {"a": 1},
        lambda: np.zeros((2, 2)), lambda: np.array([], dtype=float), lambda: np.array(["1e-7"]),
        lambda: np.linspace(0, 2e-6, rng.randint(1, 20)), lambda: np.array(1e-7),
    ]
    if depth < 2:
        kinds.append(lambda: [value(rng, depth + 1) for _ in range(rng.randint(0, 4))])
        kinds.append(lambda: tuple(value(rng, depth + 1) for _ in range(rng.randint(0, 3))))
        kinds.append(lambda: (x for x in [1e-7, value(rng, depth + 1)]))
    return rng.choice(kinds)()


OPTION_NAMES = ["c2", "yield_rule", "adhesion_radius", "work_J_per_m2", "contact.model", "young_modulus_Pa",
                "poisson_ratio", "bogus", "diameter_m", "enabled", "", "chain.count"]


def options(rng):
    return {rng.choice(OPTION_NAMES): value(rng) for _ in range(rng.randint(0, 2))}


def call(f, *args, **kw):
    try:
        f(*args, **kw)
    except ALLOWED:
        pass


def test_fuzz_contact_and_audit():
    rng = random.Random(20261221)
    for _ in range(1500):
        kw = {}
        for name in ("pair", "adhesion", "precision"):
            if rng.random() < 0.5:
                kw[name] = value(rng)
        kw.update(options(rng))
        call(shockchain.contact, value(rng), **kw)
        akw = {k: v for k, v in kw.items()}
        for name in ("tolerance", "floor"):
            if rng.random() < 0.5:
                akw[name] = value(rng)
        call(shockchain.audit, value(rng), value(rng), **akw)


def test_fuzz_run_arguments():
    rng = random.Random(7)
    base = {"chain": {"count": 3}, "hammer": {"energy_J_per_g": 1}, "time": {"end_s": 2e-9},
            "output": {"interval_s": 1e-9}}
    # time.end_s and output.interval_s are fuzzed apart (test_run.py): a random end time would make
    # runs of any length (the module refuses only those whose frames exceed memory).
    keys = ["chain.count", "hammer.velocity_m_per_s", "contact.model", "bogus.key", "output.particles",
            "particle.yield_stress_Pa", "adhesion.work_J_per_m2"]
    for _ in range(200):
        scene = rng.choice([dict(base), value(rng), {rng.choice(keys): value(rng)},
                            {**base, "chain": {"count": value(rng)}}])
        s = rng.choice([None, value(rng), [f"{rng.choice(keys)}={value(rng)}"], {rng.choice(keys): value(rng)}])
        p = rng.choice(["double", "long-double", value(rng)])
        call(shockchain.run, scene, set=s, precision=p)


def test_fuzz_is_not_vacuous():
    # The fuzz values include ones the module accepts: a clean call returns results.
    assert len(shockchain.contact(np.linspace(1e-8, 1e-6, 5), precision="mp50")["F_N"]) == 5
    with pytest.raises(TypeError):
        shockchain.contact([object()])
