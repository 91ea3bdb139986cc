"""shockchain as the oracle of your own contact law, in pytest (docs/python.md includes this file).

hertz_force() stands for the code under test: eq. (3) of Shoaib & Kari (2011) written from the paper.
shockchain.contact() evaluates the reference law on the same overlaps; below the yield overlap the
contact is elastic and the two must agree to rounding.
"""
import math

import numpy as np
import shockchain


def hertz_force(E0, nu, R1, R2, h):
    """Eq. (3): F = 4/3 E* sqrt(R0) h^(3/2), with E* of eq. (1) and R0 of eq. (2)."""
    E_star = E0 / (2 * (1 - nu**2))
    R0 = R1 * R2 / (R1 + R2)
    return 4 / 3 * E_star * math.sqrt(R0) * h**1.5


def test_my_hertz_law_matches_shockchain():
    h = np.linspace(1e-9, 1e-7, 50)  # overlaps [m] below the yield overlap (1.47e-7 m for these spheres)
    ref = shockchain.contact(h, adhesion=False)  # defaults: the paper's aluminium, 100 um diameter
    assert (ref["regime"] == "elastic").all()
    mine = np.array([hertz_force(70e9, 0.30, 50e-6, 50e-6, x) for x in h])
    # Rounding bound: hertz_force() makes 14 roundings (h**1.5 within 1 ulp counts as 2), shockchain's
    # eqs. (1)-(3) 13, each within eps/2 relative, so the two differ by at most 27/2 eps |F| < 16 eps |F|.
    tol = 16 * np.finfo(float).eps
    assert np.all(np.abs(mine - ref["F_N"]) <= tol * np.abs(ref["F_N"]))


def test_the_oracle_catches_a_wrong_law():
    # The same comparison fails for a law with the Hertz exponent off by 1e-3: the test can fail.
    h = np.linspace(1e-9, 1e-7, 50)
    ref = shockchain.contact(h, adhesion=False)["F_N"]
    wrong = np.array([hertz_force(70e9, 0.30, 50e-6, 50e-6, x) * x**1e-3 for x in h])
    assert not np.all(np.abs(wrong - ref) <= 16 * np.finfo(float).eps * np.abs(ref))
