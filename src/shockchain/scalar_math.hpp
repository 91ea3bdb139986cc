#pragma once
/// \file
/// Hot-path arithmetic helpers for the extended scalar types (docs/PERFORMANCE.md, "Extended precision:
/// where the time goes"). For double and long double every helper is the plain operator or std function
/// (bitwise neutral); only float128 and mp50 take other routes, each with the same rounding as, or a
/// bound stated beside, the route it replaces.

#include "shockchain/limb_kernels.hpp"
#include "shockchain/scalar.hpp"

#include <array>
#include <cmath>
#include <cstdlib>
#include <utility>

namespace shockchain {

namespace detail {
/// The value compared by the helpers below: the raw `__float128` of a float128 (Boost's operators
/// classify both operands for NaN/infinity first, through `isnanq`/`isinfq`/`__eqtf2`, before comparing),
/// the value itself otherwise.
template <class S> decltype(auto) cmp_value(const S& x)
{
    if constexpr (std::is_same_v<S, float128>) return x.backend().value();
    else return (x);
}

/// A cpp_bin_float with 32 more bits than \p S: the working precision of atan2_q1() for mp50.
template <class S>
using wider = mp::number<mp::cpp_bin_float<std::numeric_limits<S>::digits + 32, mp::digit_base_2>, mp::et_off>;
} // namespace detail

/// \f$a < b\f$ with IEEE semantics (false if either is NaN), without Boost's classification of float128.
template <class S> bool lt(const S& a, const S& b) { return detail::cmp_value(a) < detail::cmp_value(b); }
/// \f$a \le b\f$, as lt().
template <class S> bool le(const S& a, const S& b) { return detail::cmp_value(a) <= detail::cmp_value(b); }
/// \f$a > b\f$, as lt().
template <class S> bool gt(const S& a, const S& b) { return detail::cmp_value(a) > detail::cmp_value(b); }
/// \f$a \ge b\f$, as lt().
template <class S> bool ge(const S& a, const S& b) { return detail::cmp_value(a) >= detail::cmp_value(b); }
/// \f$x > 0\f$, as lt().
template <class S> bool positive(const S& x)
{
    if constexpr (std::is_same_v<S, float128>) return x.backend().value() > 0;
    else return x > S(0);
}

/// \f$\sqrt{x}\f$ correctly rounded to nearest, for every scalar (tested against 100 digits): `std::sqrt`
/// for double and long double; for mp50 and float128 the limb kernels of src/shockchain/limb_kernels.hpp,
/// limbs::sqrt_mp50() for a finite \f$x > 0\f$ and limbs::sqrt_f128() for a finite \f$x > 0\f$ (subnormals
/// too), other arguments going to `sqrt`. Each takes a candidate root of the integer significand from
/// long double approximations and Newton steps, and the exact integer remainder moves it to the nearest
/// integer root: the correctly rounded value by construction.
///
/// For mp50 that is Boost's `sqrt` (correctly rounded, but bit by bit: 2.9 us a call here against
/// 0.11 us). For float128 it is not `sqrtq`: libquadmath's square root misrounds about a quarter of
/// random arguments, by up to 0.75 ulp (verification/precision/atan2_sweep.cpp prints the count), and
/// costs 0.21 us against 0.05 us. Every square root in src/ goes through this function, so the hot path
/// and the closed forms the tests compare it with round alike.
template <class S> S sqrt_rn(const S& x)
{
    if constexpr (std::is_same_v<S, mp50>) {
        const auto& b = x.backend();
        if (b.sign() || b.exponent() > std::decay_t<decltype(b)>::max_exponent) return sqrt(x);  // < 0, 0, inf, NaN
        return detail::limbs::sqrt_mp50(x);
    } else if constexpr (std::is_same_v<S, float128>) {
        S r;
        return detail::limbs::sqrt_f128(x, r) ? r : sqrt(x);
    } else {
        using std::sqrt;
        return sqrt(x);
    }
}

namespace detail {
/// The wide route of atan2_q1(): \f$\operatorname{atan2}(y, x)\f$ in the first quadrant, \f$y \ge 0\f$,
/// \f$x \ge 0\f$, for mp50 (other types and arguments: `atan2` itself), in cpp_bin_float arithmetic.
///
/// Boost's generic mp50 `atan` is Newton's iteration on \f$\tan\f$ with \f$\sin\f$ and \f$\cos\f$ series
/// (29 us here). Instead, in the working precision \f$p + 32\f$ bits (detail::wider), with \f$t = y/x \le 1\f$
/// (else \f$\pi/2 - \operatorname{atan2}(x, y)\f$) and the nearest \f$t_k = k/128\f$:
/// \f[ \operatorname{atan2}(y, x) = \arctan t_k + \arctan r, \qquad r = \frac{y - x t_k}{x + y t_k},
///     \quad |r| \le \tfrac{1}{256}(1 + 2^{-50}), \qquad
///     \arctan r = \sum_{n=0}^{N-1} \frac{(-1)^n r^{2n+1}}{2n+1} \f]
/// with \f$\arctan t_k\f$ tabulated once (Boost, working precision). Truncation after \f$N\f$ terms is below
/// \f$r^{2N}\le 2^{-16N}\f$ relative, \f$< 2^{-p-32}\f$ for \f$N = \lceil (p+32)/16 \rceil\f$. Each of the
/// numerator, the denominator, the quotient, the Horner sum and the table entry carries a few units of
/// \f$2^{-p-32}\f$; the cancellation in \f$y - xt_k\f$ is weighed by \f$x t_k/((x + y t_k)\theta) \le 1.3\f$
/// for \f$k \ge 1\f$ (\f$\theta \ge t_k/1.3\f$) and absent for \f$k = 0\f$. The result, rounded once to \p S, is
/// within \f$u(1 + 2^{-25})\f$ of \f$\operatorname{atan2}\f$, \f$u = \epsilon/2\f$: inside the \f$2u\f$ that the
/// rounding bounds of eq. (15) allow for \f$\theta\f$ (tests/support/bounds.hpp).
template <class S> S atan2_q1_wide(const S& y, const S& x)
{
    if constexpr (std::is_same_v<S, mp50>) {
        using W = detail::wider<S>;
        using std::atan2;
        constexpr int K = 128;
        constexpr int N = (std::numeric_limits<W>::digits + 15) / 16;
        if (!(y >= S(0)) || !(x >= S(0)) || !is_finite(y) || !is_finite(x) || (y == S(0) && x == S(0)))
            return atan2(y, x);
        static const std::array<W, K + 1> atan_k = [] {
            std::array<W, K + 1> t{};
            for (int k = 0; k <= K; ++k) t[static_cast<std::size_t>(k)] = atan(ldexp(W(k), -7));  // atan(k / 128)
            return t;
        }();
        static const std::array<W, N> inv_odd = [] {
            std::array<W, N> c{};
            for (int n = 0; n < N; ++n) c[static_cast<std::size_t>(n)] = W(n % 2 == 0 ? 1 : -1) / W(2 * n + 1);
            return c;
        }();
        static const W half_pi = boost::math::constants::half_pi<W>();
        W Y(y), X(x);
        const bool swapped = Y > X;
        if (swapped) std::swap(Y, X);
        const double t = static_cast<double>(Y) / static_cast<double>(X);  // in [0, 1]
        const int k = static_cast<int>(std::lround(t * K));
        const W tk = ldexp(W(k), -7);  // k / 128, exact
        const W r = (Y - X * tk) / (X + Y * tk);
        const W r2 = r * r;
        W p = inv_odd[N - 1];
        for (int n = N - 2; n >= 0; --n) p = inv_odd[static_cast<std::size_t>(n)] + r2 * p;
        W th = atan_k[static_cast<std::size_t>(k)] + r * p;
        if (swapped) th = half_pi - th;
        return S(th);
    } else {
        using std::atan2;
        return atan2(y, x);
    }
}

} // namespace detail

/// \f$\operatorname{atan2}(y, x)\f$ in the first quadrant, \f$y \ge 0\f$, \f$x \ge 0\f$, for mp50 and float128
/// (double and long double: `atan2` itself).
///
/// Positive finite arguments (normal, for float128) whose exponents differ by at most 40 take
/// limbs::atan2_rn() (src/shockchain/limb_kernels.hpp): the reduction and series of atan2_q1_wide() in
/// fixed point on the significands' limbs (256 bits for mp50, 192 for float128; first 192 and 128 where
/// those decide: limbs::AtanFormatMp50Short, limbs::AtanFormatF128Short), within 3.2 units of the last
/// bit, rounded once and correctly (Ziv's test). Where that test cannot decide, and for the
/// other arguments: for mp50 detail::atan2_q1_wide() (within \f$u(1 + 2^{-25})\f$), for float128
/// libquadmath's `atan2q` (within 2.38 u in the sweep of verification/precision/atan2_sweep.cpp; it was
/// the float128 route before, and the fast path replaces it in all but the rare cases).
template <class S> S atan2_q1(const S& y, const S& x)
{
    if constexpr (std::is_same_v<S, mp50> || std::is_same_v<S, float128>) {
        S r;
        if (detail::limbs::atan2_rn(y, x, r)) return r;
    }
    if constexpr (std::is_same_v<S, mp50>) {
        return detail::atan2_q1_wide(y, x);
    } else {
        using std::atan2;
        return atan2(y, x);
    }
}

} // namespace shockchain
