/// \file
/// Dense accuracy sweep of atan_unit::atan2_unit_impl() (the double theta() of eq. (15)) against the exact
/// atan2 of its double arguments. Reference: libquadmath's atan2q on the exactly converted arguments
/// (binary128, 113 bits: its own error, about 1 ulp of binary128, is \f$2^{-60}\f$ ulp of double, invisible
/// at the printed 4 digits); the worst point of every set is re-evaluated in mp50 (Boost cpp_bin_float<50>)
/// and both references are printed.
///
/// Sets: (1) the branch: s uniform in [0, 1], x = x_of_s(s) = sqrt((1-s)(1+s)) as on the branch; (2) the
/// branch with log-uniform s in [1e-17, 1] and log-uniform 1 - s (the ends); (3) arbitrary (x, s) uniform
/// in [0, 1]^2; (4) the switch points: x = s and x = tan(pi/8) s, s = tan(pi/8) x, each +-64 ulp of x, at
/// log-uniform scales; (5) fixed end points (0, 0), (0, 1), (1, 0), (1e-300, 1), (1, 1e-300), ...
/// Both exact-residual variants are measured (FMA through std::fma, and Dekker's product).
///
/// Build and run (about 1 min on the reference machine):
///     ninja -C build atan_unit_sweep && build/verification/atan_unit_sweep [N]     (N = 10^7 by default)
#include "shockchain/contact/atan_unit.hpp"
#include "shockchain/contact/unloading_mesarovic_johnson_eq11_16.hpp"
#include "shockchain/scalar.hpp"

#include <boost/multiprecision/float128.hpp>

#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <utility>

extern "C" {
#include <quadmath.h>
}

namespace {
using shockchain::mp50;
using Q = __float128;

/// Error of y in units of the last place of the exact value r (ulp of a double at |r|).
Q ulp_err(double y, Q r)
{
    if (r == 0) return y == 0 ? Q(0) : Q(1e300);
    int ex;
    frexpq(r, &ex);                              // r = m 2^ex, m in [0.5, 1)
    const Q ulp = ldexpq(Q(1), std::max(ex - 53, -1074));
    return fabsq(Q(y) - r) / ulp;
}

double ulp_err_mp50(double y, double x, double s)
{
    const mp50 r = atan2(mp50(x), mp50(s));
    if (r == 0) return y == 0 ? 0.0 : 1e300;
    int ex;
    frexp(r, &ex);
    const mp50 ulp = ldexp(mp50(1), std::max(ex - 53, -1074));
    return static_cast<double>(abs(mp50(y) - r) / ulp);
}

struct Worst {
    double err = -1, x = 0, s = 0, y = 0;
    long n = 0;
    void add(double e, double x_, double s_, double y_)
    {
        ++n;
        if (e > err) { err = e; x = x_; s = s_; y = y_; }
    }
};

struct Set {
    std::string name;
    explicit Set(std::string n) : name(std::move(n)) {}
    Worst fma, dekker;
    void add(double x, double s)
    {
        const Q r = atan2q(Q(x), Q(s));
        const double yf = shockchain::atan_unit::atan2_unit_impl<true>(x, s);
        const double yd = shockchain::atan_unit::atan2_unit_impl<false>(x, s);
        fma.add(static_cast<double>(ulp_err(yf, r)), x, s, yf);
        dekker.add(static_cast<double>(ulp_err(yd, r)), x, s, yd);
    }
    void print() const
    {
        for (const auto* w : {&fma, &dekker})
            std::printf("%-44s %-6s n=%-9ld max %.4f ulp (mp50: %.4f) at x=%a s=%a (x=%.17g s=%.17g)\n", name.c_str(),
                        w == &fma ? "fma" : "dekker", w->n, w->err, ulp_err_mp50(w->y, w->x, w->s), w->x, w->s, w->x,
                        w->s);
    }
};
} // namespace

int main(int argc, char** argv)
{
    const long N = argc > 1 ? std::atol(argv[1]) : 10000000L;
    std::mt19937_64 rng(20111);
    std::uniform_real_distribution<double> U01(0.0, 1.0);
    using shockchain::unloading::x_of_s;

    Set branch{"branch: s uniform [0,1], x = x_of_s(s)"};
    for (long i = 0; i < N; ++i) {
        const double s = U01(rng);
        branch.add(x_of_s(s), s);
    }
    Set ends{"branch: s, 1-s log-uniform in [1e-17, 1]"};
    for (long i = 0; i < N / 10; ++i) {
        const double s = std::pow(10.0, -17.0 * U01(rng));
        ends.add(x_of_s(s), s);
        const double s1 = 1.0 - std::pow(10.0, -17.0 * U01(rng));
        ends.add(x_of_s(s1), s1);
    }
    Set pairs{"arbitrary (x, s) uniform in [0,1]^2"};
    for (long i = 0; i < N; ++i) pairs.add(U01(rng), U01(rng));
    Set sw{"switches x = s, x = c s, s = c x (+-64 ulp)"};
    const double c = shockchain::atan_unit::tan_pi_8;
    for (long i = 0; i < N / 1000; ++i) {
        const double s = std::pow(2.0, -40.0 * U01(rng)) * (1.0 + U01(rng)) / 2.0;
        for (const double x0 : {s, c * s}) {
            double xm = x0, xp = x0;
            for (int k = 0; k <= 64; ++k) {
                sw.add(xm, s);
                sw.add(xp, s);
                sw.add(s, xm);  // the mirrored pair: s = c x
                sw.add(s, xp);
                xm = std::nextafter(xm, 0.0);
                xp = std::nextafter(xp, 2.0);
            }
        }
    }
    Set fixed{"fixed ends"};
    const double tiny = 1e-300, one_m = std::nextafter(1.0, 0.0);
    const double pts[][2] = {{0, 0}, {0, 1}, {1, 0}, {1, 1}, {tiny, 1}, {1, tiny}, {tiny, tiny}, {one_m, 1},
                             {1, one_m}, {0x1p-26, 1}, {1, 0x1p-26}, {0x1p-960, 1}, {1, 0x1p-960}};
    for (const auto& p : pts) fixed.add(p[0], p[1]);
    for (const Set* st : {&branch, &ends, &pairs, &sw, &fixed}) st->print();
    return 0;
}
