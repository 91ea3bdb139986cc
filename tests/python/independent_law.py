"""An independent implementation of the particle-particle law of Shoaib & Kari (2011), from the paper
alone (no shockchain code): eqs. (1)-(3), (8)-(10), (13)-(15), with the adhesion term -A a^{3/2} on every
branch (the paper's remark after eq. (16)), the Hertz radius sqrt(R0 h) on the elastic branch, and yield
where eq. (8) reaches eq. (3). Written for any number type with +, -, *, / through a small backend
(float with math, or mpmath.mpf with mpmath), so the same code is the double and the 100-digit reference.
"""
import math


class Law:
    def __init__(self, num, sqrt, asin, pi, E0="70e9", nu="0.30", sigma_y="146e6", R="50e-6", c2="1.43", w="0.5",
                 adhesion=True):
        self.num, self.sqrt, self.asin = num, sqrt, asin
        E0, nu, sy, R, self.c2, w = (num(x) for x in (E0, nu, sigma_y, R, c2, w))
        self.E = E0 / (2 * (1 - nu * nu))                       # eq. (1)
        self.R0 = R * R / (R + R)                               # eq. (2), two equal spheres
        self.p0 = 3 * sy                                        # p0 = 3 sigma_y, after eq. (11)
        self.A = 2 * sqrt(2 * pi * w * self.E) if adhesion else num(0)  # eq. (15), second term
        self.k = 6 * pi * self.c2 * sy * self.R0                # eq. (10)
        r = 3 * self.k / (4 * self.E * sqrt(self.R0))           # eq. (8) = eq. (3) at h_y
        self.h_y = r * r
        self.h0 = self.a0 = self.h_prev = num(0)
        self.yielded = False
        self.regime = "separated"
        self.terms = num(0)  # sum of |terms| of the last force: the scale of its rounding error

    def a32(self, a):
        return a * self.sqrt(a)

    def delta(self, h0):
        """Indentation recovered when the contact opens, 2 p0 a0 / E* of eq. (14)."""
        return 2 * self.p0 * self.sqrt(2 * self.c2 * self.R0 * h0) / self.E

    def force(self, h):
        if not self.yielded and h < self.h_y:                   # eq. (3) + adhesion at a = sqrt(R0 h)
            self.regime = "elastic" if h > 0 else "separated"
            if h <= 0:
                F = self.terms = self.num(0)
            else:
                fe = 4 * self.E * self.sqrt(self.R0) * h * self.sqrt(h) / 3
                fa = self.A * self.a32(self.sqrt(self.R0 * h))
                F, self.terms = fe - fa, fe + fa
        elif not self.yielded or h >= self.h0:                  # eq. (8), a0 from eq. (9)
            self.yielded, self.h0 = True, h
            self.a0 = self.sqrt(2 * self.c2 * self.R0 * h)
            self.regime = "plastic"
            fp, fa = self.k * h, self.A * self.a32(self.a0)
            F, self.terms = fp - fa, fp + fa
        else:                                                   # eqs. (13)-(15)
            hu, d = self.h0 - h, 2 * self.p0 * self.a0 / self.E  # eq. (13): h_u = h0 - h
            self.regime = "unloading" if h < self.h_prev else "reloading"
            if hu >= d:
                self.regime = "open"
                F = self.terms = self.num(0)
            else:
                x = self.sqrt(1 - (hu / d) * (hu / d))          # a / a0 from eq. (14)
                c = 2 * self.p0 * self.a0 * self.a0
                t1, t2 = c * self.asin(x), c * x * self.sqrt(1 - x * x)
                fa = self.A * self.a32(self.a0 * x)
                F, self.terms = t1 - t2 - fa, t1 + t2 + fa
        self.h_prev = h
        return F


def double_law(**kw):
    return Law(float, math.sqrt, math.asin, math.pi, **kw)


def mp_law(mpmath, **kw):
    return Law(mpmath.mpf, mpmath.sqrt, mpmath.asin, mpmath.pi, **kw)


def regime_path(law):
    """A load / unload / reload / open / re-close path as decimal texts, from the law's own h_y and
    recovered indentation (so that it visits every regime): returns a list of str."""
    hy = float(law.h_y)
    path = [f * hy for f in (0.25, 0.5, 0.9, 1.5, 3.0, 10.0)]
    d_a = float(law.delta(law.num(10 * hy)))
    path += [10 * hy - s * d_a for s in (0.2, 0.5, 0.8, 0.3)]
    path += [12 * hy, 20 * hy]
    d_b = float(law.delta(law.num(20 * hy)))
    path += [20 * hy - s * d_b for s in (0.6, 0.99, 1.2, 1.5, 0.5, 0.1)]
    return [repr(h) for h in path]
