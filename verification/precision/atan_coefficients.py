#!/usr/bin/python3
"""Coefficients and constants of src/shockchain/fast/atan_unit.hpp (the fast backend's double atan2 of theta).

atan(u) = u + u^3 P(u^2) on |u| <= tan(pi/8) (the reduced argument of the three-octant reduction,
with a small margin: the switch tests x <= c s, s < c x are rounded).  P(v), v = u^2, is fitted to
f(v) = (atan(sqrt v) - sqrt v) / v^(3/2) by mpmath.chebyfit (interpolation at Chebyshev nodes of
[0, V], V = 0.41422^2, near-minimax; f is analytic on [0, V], its nearest singularity is v = -1)
in 60-digit arithmetic, then each coefficient is rounded to the nearest double.  The figure of merit is
the error of the rounded polynomial in theta relative to |u|, v |P(v) - f(v)| (u^3 (P - f) / u), in
units of 2^-53, maximised on a 3001-point grid of [0, V].  Prints the C++ initialisers.

Usage: verification/precision/atan_coefficients.py          (about 2 s)
"""
import mpmath as mp

mp.mp.dps = 60
N = 12                        # coefficients c0..c11 of P: atan to u^25
V = mp.mpf("0.41422") ** 2    # tan(pi/8) = 0.414213562...
U = mp.mpf(2) ** -53          # unit roundoff of double


def f(v):
    if v == 0:
        return mp.mpf(-1) / 3
    r = mp.sqrt(v)
    return (mp.atan(r) - r) / (v * r)


def hexd(x):
    return float(x).hex()


c = mp.chebyfit(f, [0, V], N)[::-1]           # ascending powers of v
cd = [mp.mpf(float(ck)) for ck in c]          # rounded to double
grid = [V * mp.mpf(i) / 3000 for i in range(3001)]
err_exact = max(abs(v * (mp.polyval(c[::-1], v) - f(v))) for v in grid)
err_double = max(abs(v * (mp.polyval(cd[::-1], v) - f(v))) for v in grid)
print(f"// N = {N}, V = {mp.nstr(V, 8)}: max v|P - f| = {mp.nstr(err_exact / U, 3)} u (exact coefficients), "
      f"{mp.nstr(err_double / U, 3)} u (rounded to double), u = 2^-53")
for k, ck in enumerate(cd):
    print(f"    {hexd(ck)},  // c{k} = {mp.nstr(ck, 17)}")
# Two-double constants: hi = RN(C), lo = RN(C - hi).
for name, C in (("pi/2", mp.pi / 2), ("pi/4", mp.pi / 4), ("tan(pi/8)", mp.tan(mp.pi / 8))):
    hi = mp.mpf(float(C))
    lo = mp.mpf(float(C - hi))
    print(f"// {name}: hi = {hexd(hi)}, lo = {hexd(lo)}, |C - hi - lo| = {mp.nstr(abs(C - hi - lo), 3)}")
