#pragma once
/// \file
/// Rounding-error bounds of the unloading brackets, shared by the tests that need them. Each returns
/// a bound in units of u = eps<S>/2, relative to the exact value, for the code's evaluation in S at the
/// exact branch coordinate s and x = x_of_s(s) (whose relative error xi <= 2.5 u). Derivations:
/// tests/contact/test_unloading_mesarovic_johnson_eq11_16.cpp, where each bound is checked against a
/// 100-digit reference.

#include "shockchain/scalar.hpp"
#include "support/reference.hpp"

#include <boost/math/special_functions/gamma.hpp>

#include <cmath>
#include <type_traits>

namespace shockchain::test::bounds {

/// Allowance for the atan2 of unloading::theta() (\f$\theta\f$), in units of u. theta() is the library atan2
/// of each scalar; the allowances rest on measurement, since no library involved documents a bound. The
/// measurement: the worst relative error against atan2 at 100 digits of the same inputs, over random
/// first-quadrant points from fixed seeds (each coordinate from four uniform doubles, so every bit of
/// the type is random): 1e5 each on the unloading branch (x = x_of_s(s)), arbitrary (x, s), and near the
/// ends of the branch (1 - s or s log-uniform down to 1e-30); for mp50 2e4 + 6e4 of each (a throwaway
/// program beside verification/precision/atan2_sweep.cpp, 2026-12-21, 2-core AMD EPYC, Debian 12, glibc 2.36,
/// Boost 1.74):
/// - double, glibc atan2: worst 0.99 u; allowance 1 ulp = 2 u;
/// - long double, glibc atan2l: worst 1.07 u; allowance 1 ulp = 2 u;
/// - float128, libquadmath atan2q (through Boost's float128): worst 2.38 u (the same 2.38 u as in 3e5
///   points of the earlier atan2_sweep.cpp); allowance 3 u;
/// - mp50: theta() evaluates Boost's generic atan2 (the quotient y/x, then Newton steps on tan with Boost's
///   sin and cos, no guard digits) in a type with 32 more bits and rounds once. That generic atan2 was
///   measured at mp50's own precision at up to 10.5 u (9.1, 10.5 and 9.0 u in three samples of 6e4); in
///   the wider type an error of even 2^10 of its units is 2^-22 of mp50's u, so theta() is within
///   u (1 + 2^-21) after the one rounding: allowance 1 ulp = 2 u, derived.
/// The premise is itself tested ("the library atan2 is within bounds::atan2_u",
/// tests/contact/test_unloading_mesarovic_johnson_eq11_16.cpp, with the worst points above).
template <class S> double atan2_u()
{
    if constexpr (std::is_same_v<S, float128>) return 3.0;
    else return 2.0;
}

/// Upper bound on the number of series terms summed before |term| <= eps sum (term ratio <= x^2).
template <class S> double series_terms(const S& x)
{
    const double r = to_double(x * x);
    return r <= 0 ? 1 : 2 + std::ceil(std::log(to_double(eps<S>())) / std::log(r));
}

/// g(x) = asin x - x s, as g_bracket().
template <class S> double g_u(const S& x, const Ref& s)
{
    const Ref X = sqrt(1 - s * s), th = asin(X), g = th - X * s;
    if (x * x < S(1) / S(16)) {
        // Series in x: xi times the condition x g'/g = 2x^3/(s g); term n carries (4n + 4) u, weighted by
        // x^(2n) <= 16^-n: 4.3 u; recursive summation: one u per term; truncation eps/15 = 0.13 u.
        return 2.5 * to_double(2 * X * X * X / (s * g)) + 4.3 + series_terms(x) + 0.13;
    }
    // atan2(x, s) - x s: dg/dx = s - s = 0 on x^2 + s^2 = 1 (xi cancels at first order); atan2
    // (atan2_u of theta), the product (u of x s), the difference (u of g).
    return to_double((atan2_u<S>() * th + X * s + g) / g);
}

/// I(x) = x - s asin x - x^3/3, as energy_bracket().
template <class S> double I_u(const S& x, const Ref& s)
{
    const Ref X = sqrt(1 - s * s), th = asin(X), g = th - X * s, I = X - s * th - X * X * X / 3;
    if (S(2) * x * x < S(1)) {
        // Series in x: xi times the condition x I'/I = x^2 g/(s I); term n carries (4n + 7) u, weighted by
        // x^(2n) <= 2^-n: 11 u; summation: one u per term; truncation: at most eps sum = 2 u.
        return 2.5 * to_double(X * X * g / (s * I)) + 11 + series_terms(x) + 2;
    }
    // x - s atan2(x, s) - x^3/3: dI/dx = 1 - s^2 - x^2 = 0 (xi cancels); atan2 (atan2_u of s theta),
    // the product (u), x^3/3 (3 u of it), two differences (u of |x - s theta| and of I).
    return to_double(((atan2_u<S>() + 1) * s * th + X * X * X + abs(X - s * th) + I) / I);
}

/// The complete beta B(7/4, 1/2) = G(7/4) G(1/2) / G(9/4) in Ref.
inline Ref beta_complete_7_4_1_2()
{
    static const Ref B = boost::math::tgamma(Ref(7) / 4) * boost::math::tgamma(Ref(1) / 2) / boost::math::tgamma(Ref(9) / 4);
    return B;
}

/// B(x^2; 7/4, 1/2) of energy_adhesive(), given the exact B in Ref: Boost's ibeta within 10 ulp (20 u).
template <class S> double B_u(const S& s_S, const Ref& s, const Ref& B)
{
    const Ref X = sqrt(1 - s * s);
    if (S(2) * s_S >= S(1)) {
        // Direct B(z) with z = x^2 rounded (2 xi + u = 6 u), condition z B'(z)/B = x^(7/2)/(s B).
        return 20 + 6 * to_double(pow(X, Ref(7) / 2) / (s * B));
    }
    // B(1) - B(s^2; 1/2, 7/4): two ibeta (20 u of each term), s^2 (u, condition 1/2 in the second term),
    // the difference (u of B), relative to B.
    const Ref B1 = beta_complete_7_4_1_2(), Bs = B1 - B;
    return to_double((20 * B1 + 20.5 * Bs + B) / B);
}

} // namespace shockchain::test::bounds
