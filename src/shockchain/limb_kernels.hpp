#pragma once
/// \file
/// Square roots and first-quadrant atan2 of mp50 and float128 on the significands' 64-bit limbs
/// (docs/PERFORMANCE.md, "Extended precision: where the time goes"). cpp_bin_float arithmetic costs
/// 65-100 ns an operation here and soft-float binary128 25-30 ns, so a square root built from them
/// (Newton in 32 extra bits for mp50) or libquadmath's `sqrtq` costs 0.2-1.4 us; the same values from
/// integer limbs, long double approximations and an exact integer rounding step cost a fraction of that.
/// The square roots are correctly rounded by construction (tested against 100 digits): the
/// approximations only choose the candidate, the exact remainder decides it. (`sqrtq` is not correctly
/// rounded: see sqrt_rn().) The atan2 is a fixed-point evaluation with a derived error bound, rounded
/// once with Ziv's test, so correctly rounded where it decides.

#include "shockchain/f128_arith.hpp"
#include "shockchain/scalar.hpp"

#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

namespace shockchain::detail::limbs {

using u64 = std::uint64_t;
__extension__ typedef unsigned __int128 u128;  // GNU extension (g++ and clang); __extension__ for -Wpedantic
__extension__ typedef __int128 i128;

/// An integer of \p N 64-bit limbs, least significant first; unsigned, or two's complement where a
/// function says so.
template <std::size_t N> using Big = std::array<u64, N>;

/// The full product \f$ab\f$, column by column (product scanning: each column's limb products summed in
/// a three-limb accumulator, which keeps the carry chains short; the limb products are exact in 128 bits).
template <std::size_t A, std::size_t B> Big<A + B> mul(const Big<A>& a, const Big<B>& b)
{
    Big<A + B> r{};
    u128 acc = 0;  // the low two limbs of the column sum
    u64 acc_hi = 0;  // its third limb
#pragma GCC unroll 16
    for (std::size_t k = 0; k + 1 < A + B; ++k) {
        const std::size_t i0 = k < B ? 0 : k - B + 1;
#pragma GCC unroll 8
        for (std::size_t i = i0; i < A && i <= k; ++i) {
            const u128 p = static_cast<u128>(a[i]) * b[k - i];
            acc += p;
            acc_hi += acc < p;
        }
        r[k] = static_cast<u64>(acc);
        acc = (acc >> 64) | (static_cast<u128>(acc_hi) << 64);
        acc_hi = 0;
    }
    r[A + B - 1] = static_cast<u64>(acc);
    return r;
}

/// \f$\lfloor ab / 2^{64N} \rfloor\f$: the product of two fixed-point numbers in units of \f$2^{-64N}\f$.
template <std::size_t N> Big<N> mulhi(const Big<N>& a, const Big<N>& b)
{
    const Big<2 * N> p = mul(a, b);
    Big<N> r{};
    for (std::size_t i = 0; i < N; ++i) r[i] = p[N + i];
    return r;
}

/// \f$a + b \bmod 2^{64N}\f$ (also two's complement addition).
template <std::size_t N> Big<N> add(const Big<N>& a, const Big<N>& b)
{
    Big<N> r{};
    u64 carry = 0;
    for (std::size_t i = 0; i < N; ++i) {
        const u128 t = static_cast<u128>(a[i]) + b[i] + carry;
        r[i] = static_cast<u64>(t);
        carry = static_cast<u64>(t >> 64);
    }
    return r;
}

/// \f$a - b \bmod 2^{64N}\f$ (two's complement subtraction).
template <std::size_t N> Big<N> sub(const Big<N>& a, const Big<N>& b)
{
    Big<N> r{};
    u64 borrow = 0;
    for (std::size_t i = 0; i < N; ++i) {
        const u128 t = static_cast<u128>(a[i]) - b[i] - borrow;
        r[i] = static_cast<u64>(t);
        borrow = static_cast<u64>(t >> 64) & 1U;
    }
    return r;
}

/// True if the two's complement \p a is negative.
template <std::size_t N> bool negative(const Big<N>& a) { return (a[N - 1] >> 63) != 0; }

/// \f$-a\f$ (two's complement).
template <std::size_t N> Big<N> neg(const Big<N>& a) { return sub(Big<N>{}, a); }

/// Sign of \f$a - b\f$ for unsigned \p a, \p b: -1, 0 or 1.
template <std::size_t N> int cmp(const Big<N>& a, const Big<N>& b)
{
    for (std::size_t i = N; i-- > 0;)
        if (a[i] != b[i]) return a[i] < b[i] ? -1 : 1;
    return 0;
}

/// Unsigned \p a in \p N limbs: zero-extended, or its low \p N limbs (the caller knows it fits).
template <std::size_t N, std::size_t M> Big<N> resize(const Big<M>& a)
{
    Big<N> r{};
    for (std::size_t i = 0; i < M && i < N; ++i) r[i] = a[i];
    return r;
}

/// \f$\lfloor a / 2^{p} \rfloor \bmod 2^{64}\f$ for unsigned \p a, \f$p \ge 0\f$.
template <std::size_t N> u64 bits64(const Big<N>& a, int p)
{
    const std::size_t i = static_cast<std::size_t>(p / 64);
    const int s = p % 64;
    const u64 lo = i < N ? a[i] : 0;
    const u64 hi = i + 1 < N ? a[i + 1] : 0;
    return s == 0 ? lo : (lo >> s) | (hi << (64 - s));
}

/// \f$a\,2^{s}\f$ for unsigned \p a, \f$0 \le s\f$, the result assumed to fit in \p N limbs.
template <std::size_t N, std::size_t M> Big<N> shl(const Big<M>& a, int s)
{
    Big<N> r{};
    const std::size_t q = static_cast<std::size_t>(s / 64);
    const int b = s % 64;
    for (std::size_t i = 0; i < M; ++i) {
        if (i + q < N) r[i + q] |= a[i] << b;
        if (b != 0 && i + q + 1 < N) r[i + q + 1] |= a[i] >> (64 - b);
    }
    return r;
}

/// \f$2^{e}\f$ as a long double for \f$|e| \le 1022\f$, through the double built from its bits (`ldexpl` is
/// a library call, a fifth of the square root's time when it was used; a table lookup and building the
/// long double from its ten bytes measured slower).
inline long double pow2l(int e)
{
    return static_cast<long double>(std::bit_cast<double>(static_cast<u64>(e + 1023) << 52));
}

/// Unsigned \p a as a long double from its leading 64 bits (truncated: relative error below
/// \f$2^{-63}\f$), 0 for 0.
template <std::size_t N> long double to_ld(const Big<N>& a)
{
    for (std::size_t i = N; i-- > 0;) {
        if (a[i] == 0) continue;
        const int lead = static_cast<int>(64 * i) + 63 - __builtin_clzll(a[i]);  // the leading bit
        const int p = lead < 63 ? 0 : lead - 63;
        return static_cast<long double>(bits64(a, p)) * pow2l(p);
    }
    return 0.0L;
}

/// Two's complement \p a as a long double, as to_ld().
template <std::size_t N> long double to_ld_signed(const Big<N>& a)
{
    return negative(a) ? -to_ld(neg(a)) : to_ld(a);
}

/// A signed 128-bit integer sign-extended to \p N limbs.
template <std::size_t N> Big<N> from_i128(i128 v)
{
    Big<N> r{};
    const u64 fill = v < 0 ? ~u64{0} : 0;
    r.fill(fill);
    r[0] = static_cast<u64>(static_cast<u128>(v));
    r[1] = static_cast<u64>(static_cast<u128>(v) >> 64);
    return r;
}

/// The significand of a finite nonzero mp50: \f$x = \pm M\,2^{E - 167}\f$, \f$2^{167} \le M < 2^{168}\f$.
inline Big<3> significand(const mp50& x)
{
    const auto* l = x.backend().bits().limbs();
    return {l[0], l[1], l[2]};
}

/// The candidate \p R for \f$\operatorname{RN}(\sqrt{N})\f$ moved to the correctly rounded root by the exact
/// remainder \f$D = N - R^2\f$: \f$R\f$ is the nearest integer to \f$\sqrt N\f$ iff \f$-R < D \le R\f$
/// (\f$(R \pm \tfrac12)^2 = R^2 \pm R + \tfrac14\f$, \f$N\f$ an integer; a tie is impossible, its square
/// would not be an integer). Each step moves \p R by one, so a candidate within a few units of
/// \f$\sqrt N\f$ (the caller's) costs a few steps at most. \f$N\f$ has at least twice the limbs of \f$R\f$ and
/// \f$R^2 < 2^{64 NL - 1}\f$ (the sign bit of \f$D\f$).
template <std::size_t NL, std::size_t RL> Big<RL> round_root(const Big<NL>& N, Big<RL> R)
{
    static_assert(NL >= 2 * RL);
    Big<NL> D = sub(N, resize<NL>(mul(R, R)));
    Big<RL> one{};
    one[0] = 1;
    for (;;) {
        const Big<NL> Rn = resize<NL>(R);
        if (!negative(D) && cmp(D, Rn) > 0) {  // D > R: the root is above R + 1/2
            D = sub(sub(D, add(Rn, Rn)), resize<NL>(one));
            R = add(R, one);
        } else if (negative(D) && cmp(neg(D), Rn) >= 0) {  // D <= -R: below R - 1/2
            D = sub(add(D, add(Rn, Rn)), resize<NL>(one));
            R = sub(R, one);
        } else {
            return R;
        }
    }
}

/// The candidate root of sqrt_mp50(): \f$\sqrt N\f$ within a few units, for \f$2^{334} \le N < 2^{336}\f$.
///
/// - \f$y_0\f$: `sqrtl` of the leading 64 bits of \f$N\f$, truncated to 64 bits at scale \f$2^{104}\f$:
///   relative error below \f$2^{-62}\f$, so \f$|y_0 - \sqrt N| < 2^{106}\f$.
/// - One Newton step \f$y_1 = y_0 + (N - y_0^2)/(2y_0)\f$: the remainder from the top 128 bits of \f$N\f$ and
///   \f$y_0^2\f$ (exact in 128 bits, the difference below \f$2^{68}\f$ in magnitude) plus the next 64 bits of
///   \f$N\f$, the quotient in long double (relative error a few \f$2^{-64}\f$), truncated at \f$2^{46}\f$
///   (the correction, below \f$2^{107}\f$, is then below \f$2^{61}\f$ units: an int64).
///   Newton's own error \f$(y_0 - \sqrt N)^2/(2y_0) < 2^{212-168} = 2^{44}\f$; the quotient's below
///   \f$2^{107-61}\f$, the truncation \f$2^{46}\f$; in all \f$|y_1 - \sqrt N| < 2^{48}\f$.
/// - A second step with the exact remainder \f$N - y_1^2\f$ (six limbs, magnitude below \f$2^{217}\f$) and a
///   long double quotient (absolute error below \f$2^{48-61} = 2^{-13}\f$), rounded to an integer: within
///   one unit of \f$\sqrt N\f$ (Newton's error \f$2^{96}/2^{168}\f$ is negligible).
inline Big<3> root_candidate_mp50(const Big<6>& N)
{
    using std::int64_t;
    long double y0l = std::sqrt(static_cast<long double>(bits64(N, 272)) * pow2l(272)) * pow2l(-104);
    if (y0l >= 0x1.fffffffffffffffep63L) y0l = 0x1.fffffffffffffffep63L;  // 2^64 - 1: sqrt(N) < 2^168
    const u64 y0 = static_cast<u64>(y0l);                                     // in [2^63, 2^64)
    // Step 1, in units of 2^208 for the remainder and of 2^46 for the correction (below 2^61 in magnitude).
    const u128 top = (static_cast<u128>(bits64(N, 272)) << 64) | bits64(N, 208);
    const i128 r1 = static_cast<i128>(top - static_cast<u128>(y0) * y0);
    const long double d1 = static_cast<long double>(r1) + static_cast<long double>(bits64(N, 144)) * pow2l(-64);
    const auto c1 = static_cast<int64_t>(d1 / static_cast<long double>(y0) * pow2l(103 - 46));
    const Big<3> y1 = add(shl<3>(Big<1>{y0}, 104), shl<3>(from_i128<3>(c1), 46));  // shl of the two's complement: exact mod 2^192
    // Step 2.
    const long double c2 = to_ld_signed(sub(N, mul(y1, y1))) / (2 * to_ld(y1));
    return add(y1, from_i128<3>(static_cast<int64_t>(c2 + (c2 < 0 ? -0.5L : 0.5L))));
}

/// \f$\operatorname{RN}(\sqrt x)\f$ for a finite \f$x > 0\f$: with \f$x = M\,2^{E-167}\f$ and
/// \f$N = M\,2^{t}\f$, \f$t \in \{167, 168\}\f$ of the parity of \f$E\f$ (so that \f$E - 167 - t\f$ is even and
/// \f$2^{334} \le N < 2^{336}\f$), \f$\sqrt x = \sqrt N\, 2^{(E - 167 - t)/2}\f$ and the significand of the
/// result is the nearest integer \f$R\f$ to \f$\sqrt N\f$, \f$2^{167} \le R \le 2^{168}\f$ (the upper end
/// renormalised).
[[gnu::noinline]] inline mp50 sqrt_mp50(const mp50& x)
{
    const int E = static_cast<int>(x.backend().exponent());
    const int t = (E & 1) == 0 ? 167 : 168;
    const Big<6> N = shl<6>(significand(x), t);
    Big<3> R = round_root(N, root_candidate_mp50(N));
    int F = 167 + (E - 167 - t) / 2;
    if (R[2] >> 40 != 0) {  // R = 2^168
        R = {0, 0, u64{1} << 39};
        ++F;
    }
    mp50 r = x;
    auto* l = r.backend().bits().limbs();
    l[0] = R[0];
    l[1] = R[1];
    l[2] = R[2];
    r.backend().exponent() = F;
    return r;
}


/// The candidate root of sqrt_f128(): \f$\sqrt N\f$ within one unit, for \f$2^{224} \le N < 2^{226}\f$.
/// \f$y_0\f$: `sqrtl` of the leading 64 bits of \f$N\f$ truncated to 64 bits at scale \f$2^{49}\f$ (relative
/// error below \f$2^{-62}\f$, \f$|y_0 - \sqrt N| < 2^{51}\f$); one Newton step with the exact remainder
/// \f$N - y_0^2\f$ (four limbs) and a long double quotient (absolute error below \f$2^{52-61}\f$), rounded:
/// Newton's own error \f$(y_0 - \sqrt N)^2/(2y_0) < 2^{102-113}\f$, so within one unit.
inline Big<2> root_candidate_f128(const Big<4>& N)
{
    long double y0l = std::sqrt(static_cast<long double>(bits64(N, 162)) * pow2l(162)) * pow2l(-49);
    if (y0l >= 0x1.fffffffffffffffep63L) y0l = 0x1.fffffffffffffffep63L;  // sqrt(N) < 2^113
    const u64 y0 = static_cast<u64>(y0l);
    const u128 y0sq = static_cast<u128>(y0) * y0;
    const Big<4> rem = sub(N, shl<4>(Big<2>{static_cast<u64>(y0sq), static_cast<u64>(y0sq >> 64)}, 98));
    const long double c = to_ld_signed(rem) / (2 * static_cast<long double>(y0) * pow2l(49));
    return add(shl<2>(Big<1>{y0}, 49), from_i128<2>(static_cast<std::int64_t>(c + (c < 0 ? -0.5L : 0.5L))));
}

/// \f$\operatorname{RN}(\sqrt x)\f$ for a finite \f$x > 0\f$ of IEEE binary128 (\p bits its two 64-bit halves,
/// low first), as sqrt_mp50(): \f$x = M\,2^{E - 112}\f$ with \f$2^{112} \le M < 2^{113}\f$ (a subnormal's
/// significand shifted up to that range, its exponent lowered to match), \f$N = M\,2^{t}\f$,
/// \f$t \in \{112, 113\}\f$ of the parity of \f$E\f$, \f$2^{224} \le N < 2^{226}\f$, and the significand of the
/// result is the nearest integer to \f$\sqrt N\f$. The root of a subnormal is normal.
inline std::array<u64, 2> sqrt_f128_bits(const std::array<u64, 2>& bits)
{
    const u64 biased = (bits[1] >> 48) & 0x7fff;
    Big<2> M{bits[0], bits[1] & ((u64{1} << 48) - 1)};
    int E = static_cast<int>(biased) - 16383;
    if (biased == 0) {  // subnormal: x = fraction 2^(-16382 - 112)
        const int lead = M[1] != 0 ? 64 + 63 - __builtin_clzll(M[1]) : 63 - __builtin_clzll(M[0]);
        M = shl<2>(M, 112 - lead);
        E = -16382 - (112 - lead);
    } else {
        M[1] |= u64{1} << 48;
    }
    const int t = (E & 1) == 0 ? 112 : 113;
    const Big<4> N = shl<4>(M, t);
    Big<2> R = round_root(N, root_candidate_f128(N));
    int F = 112 + (E - 112 - t) / 2;
    if (R[1] >> 49 != 0) {  // R = 2^113
        R = {0, u64{1} << 48};
        ++F;
    }
    return {R[0], (static_cast<u64>(F + 16383) << 48) | (R[1] & ((u64{1} << 48) - 1))};
}

/// sqrt_f128_bits() for a float128: true and \p r set for a finite \p x > 0 (subnormals included),
/// false otherwise (zero, negative, infinite, NaN: the caller takes `sqrt`).
[[gnu::noinline]] inline bool sqrt_f128(const float128& x, float128& r)
{
    const std::array<u64, 2> b = f128_arith::halves(x.backend().value());
    const u64 biased = (b[1] >> 48) & 0x7fff;
    if ((b[1] >> 63) != 0 || biased == 0x7fff || (biased == 0 && b[0] == 0 && b[1] == 0)) return false;
    const std::array<u64, 2> rb = sqrt_f128_bits(b);
    r = float128(f128_arith::from_halves(rb[0], rb[1]));
    return true;
}

/// A finite long double \f$c = \pm m\,2^{s}\f$ as its 64-bit significand \f$m\f$ (leading bit set unless
/// \f$c = 0\f$), the exponent \f$s\f$ and the sign, from its bits.
struct LdParts {
    u64 m;
    int s;
    bool neg;
};
inline LdParts ld_parts(long double c)
{
    struct Bits {
        u64 significand;
        std::uint16_t sign_exponent;
    } b{};
    std::memcpy(&b, &c, sizeof b);
    return {b.significand, (b.sign_exponent & 0x7fff) - 16383 - 63, (b.sign_exponent >> 15) != 0};
}

/// A positive finite value as \f$M\,2^{E - P + 1}\f$, \f$2^{P-1} \le M < 2^{P}\f$ (\f$P\f$ the precision).
template <std::size_t SL> struct Unpacked {
    Big<SL> m;
    int e;
};

/// The two scalars of the limb kernels' atan2: the significand's limbs \p SL, its precision \p P, the
/// fixed-point fraction limbs \p L (unit \f$U = 2^{-64L}\f$) and the Horner split (see atan2_fixed()).
template <class S> struct AtanFormat;
template <> struct AtanFormat<mp50> {
    static constexpr std::size_t SL = 3, L = 4;
    static constexpr int P = 168;
    static constexpr int max_d = 40, far_d = 0, min_guard = 64 * static_cast<int>(L) - 41 - P;  // see atan2_fixed()
    static constexpr std::size_t top = 15, two_limb_low = 8, three_limb_low = 4;  // q_15..q_8, q_7..q_4, q_3..q_1
    /// False for zero, negative, infinite or NaN.
    static bool unpack(const mp50& x, Unpacked<SL>& u)
    {
        const auto& b = x.backend();
        if (b.sign() || b.exponent() > std::decay_t<decltype(b)>::max_exponent) return false;
        u = {significand(x), static_cast<int>(b.exponent())};
        return true;
    }
    static mp50 pack(const Big<SL>& m, int e)
    {
        mp50 r(1);  // a normalised value whose limbs and exponent are replaced
        auto* l = r.backend().bits().limbs();
        for (std::size_t i = 0; i < SL; ++i) l[i] = m[i];
        r.backend().exponent() = e;
        return r;
    }
};
template <> struct AtanFormat<float128> {
    static constexpr std::size_t SL = 2, L = 3;
    static constexpr int P = 113;
    static constexpr int max_d = 40, far_d = 0, min_guard = 64 * static_cast<int>(L) - 41 - P;  // see atan2_fixed()
    static constexpr std::size_t top = 11, two_limb_low = 4, three_limb_low = 1;  // q_11..q_4, q_3..q_1
    /// False for zero, subnormal, negative, infinite or NaN.
    static bool unpack(const float128& x, Unpacked<SL>& u)
    {
        const std::array<u64, 2> b = f128_arith::halves(x.backend().value());
        const u64 biased = (b[1] >> 48) & 0x7fff;
        if ((b[1] >> 63) != 0 || biased == 0 || biased == 0x7fff) return false;
        u = {{b[0], (b[1] & ((u64{1} << 48) - 1)) | (u64{1} << 48)}, static_cast<int>(biased) - 16383};
        return true;
    }
    static float128 pack(const Big<SL>& m, int e)
    {
        return float128(f128_arith::from_halves(m[0], (static_cast<u64>(e + 16383) << 48) | (m[1] & ((u64{1} << 48) - 1))));
    }
};

/// The short float128 format of atan2_fixed(): two fraction limbs, \f$U = 2^{-128}\f$. The angle is an
/// absolute quantity in \f$U\f$, so two limbs leave \f$128 - 112 - \lceil -\log_2\theta \rceil\f$ bits below its
/// significand: 15 or more for \f$\theta \ge 1/2\f$, as on the unloading branch, where \f$\theta\f$ lies
/// between \f$\arcsin(1/4)\f$ and \f$\pi/2\f$ (unloading::theta()). round_fixed() asks for at least 12
/// (min_guard), so that Ziv's test decides all but about \f$17/2^{12}\f$ of them.
/// - Exponents \f$d \le 7\f$ apart (max_d): \f$\nu\f$ and \f$\delta\f$ as in the other formats, exact in two
///   limbs (below \f$2^{113 + 7 + 7} = 2^{127}\f$).
/// - \f$9 \le d \le 120\f$ (far_d): \f$Y/X < 2^{1-d} \le 2^{-8}\f$, so \f$k = 0\f$ and \f$r = M_y / (M_x 2^d)\f$
///   is formed from \f$2^{128-d} M_y\f$ (four limbs) over \f$M_x\f$: exact, whatever \f$d\f$. This is the case
///   at the start of unloading, where \f$s \ll x\f$ and \f$\theta = \pi/2 - \operatorname{atan2}(s, x)\f$.
/// - \f$d = 8\f$ and \f$d > 120\f$ decline (the three-limb format takes them).
///
/// The series to \f$q_7\f$ (truncation \f$2^{-8 \cdot 17}/17 < 2^{-8}U\f$), with \f$q_7..q_4\f$ in one limb (unit
/// \f$2^{-64}\f$, weighed by \f$|r|^9 \le 2^{-72}\f$ in the angle: below \f$2^{-6}U\f$, as for the other formats)
/// and \f$q_3..q_1\f$ in two. It takes about a third of the limb products of the three-limb format;
/// atan2_rn() tries it first and falls back to AtanFormat<float128>.
struct AtanFormatF128Short : AtanFormat<float128> {
    static constexpr std::size_t L = 2;
    static constexpr int max_d = 7, far_d = 120, min_guard = 12;
    static constexpr std::size_t top = 7, one_limb_low = 4;  // q_7..q_4, q_3..q_1
};

/// The short mp50 format of atan2_fixed(): three fraction limbs, \f$U = 2^{-192}\f$, as AtanFormatF128Short
/// is to float128's three. An angle of \f$1/4\f$ or more leaves at least \f$192 - 2 - 167 = 23\f$ bits below
/// its 168-bit significand, so Ziv's test decides all but about \f$17/2^{23}\f$ of them.
/// - Exponents \f$d \le 8\f$ apart: \f$\nu\f$ and \f$\delta\f$ as in the other formats, exact in three limbs
///   (\f$\delta < 2^{168 + 7 + 8 + 1} = 2^{184}\f$).
/// - \f$9 \le d \le 180\f$: \f$k = 0\f$, \f$r\f$ from \f$2^{192-d} M_y\f$ (six limbs) over \f$M_x\f$, as in
///   AtanFormatF128Short.
///
/// The series of the three-limb float128 format (to \f$q_{11}\f$: truncation \f$2^{-200}/25 < 2^{-8}U\f$;
/// \f$q_{11}..q_4\f$ in two limbs, weighed by \f$|r|^9 \le 2^{-72}\f$: \f$2^{-200} = 2^{-8}U\f$), in place of the
/// four-limb format's 15 terms in up to four limbs.
struct AtanFormatMp50Short : AtanFormat<mp50> {
    static constexpr std::size_t L = 3;
    static constexpr int max_d = 8, far_d = 180, min_guard = 12;
    static constexpr std::size_t top = 11, two_limb_low = 4;  // q_11..q_4, q_3..q_1
};

/// The short format that atan2_rn() tries first for \p S.
template <class S> struct AtanShort;
template <> struct AtanShort<float128> {
    using type = AtanFormatF128Short;
};
template <> struct AtanShort<mp50> {
    using type = AtanFormatMp50Short;
};

/// The fixed-point tables of atan2_fixed(), in units of \f$U = 2^{-64L}\f$: \f$\arctan(k/128)\f$,
/// \f$k = 0 \ldots 128\f$, and \f$\pi/2\f$ (\f$L + 1\f$ limbs) rounded to nearest from Boost at 320 bits, and
/// \f$\lfloor 2^{64j}/(2n+1) \rfloor\f$ in \f$j = L\f$, 3 (for \f$L \ge 3\f$), 2 and 1 limbs (exact integer division; the shorter ones
/// are the leading limbs of the longer).
template <std::size_t L> struct AtanTables {
    std::array<Big<L + 1>, 129> atan_k{};
    Big<L + 1> half_pi{};
    std::array<Big<L>, 16> inv_odd{};  // entry 0 unused (the leading term is r itself)
    std::array<Big<3>, 16> inv_odd3{};  // for L >= 3
    std::array<Big<2>, 16> inv_odd2{};
    std::array<Big<1>, 16> inv_odd1{};
    AtanTables()
    {
        using R = mp::number<mp::cpp_bin_float<320, mp::digit_base_2>, mp::et_off>;
        const auto fixed = [](const R& v) {  // v 2^(64L) rounded to an integer (exact in R), limb by limb
            R n = floor(ldexp(v, static_cast<int>(64 * L)) + R(0.5));
            Big<L + 1> r{};
            for (std::size_t i = L + 1; i-- > 0;) {
                const R hi = floor(ldexp(n, -static_cast<int>(64 * i)));
                r[i] = hi.template convert_to<u64>();
                n -= ldexp(hi, static_cast<int>(64 * i));
            }
            return r;
        };
        for (int k = 0; k <= 128; ++k) atan_k[static_cast<std::size_t>(k)] = fixed(atan(ldexp(R(k), -7)));
        half_pi = fixed(boost::math::constants::half_pi<R>());
        for (std::size_t n = 1; n < inv_odd.size(); ++n) {
            const u64 d = 2 * n + 1;
            u128 rem = 1;  // long division of 2^(64L) by d, limb by limb from the top
            for (std::size_t i = L; i-- > 0;) {
                const u128 cur = rem << 64;
                inv_odd[n][i] = static_cast<u64>(cur / d);
                rem = cur % d;
            }
            if constexpr (L >= 3)
                for (std::size_t i = 0; i < 3; ++i) inv_odd3[n][i] = inv_odd[n][L - 3 + i];
            for (std::size_t i = 0; i < 2; ++i) inv_odd2[n][i] = inv_odd[n][L - 2 + i];
            inv_odd1[n][0] = inv_odd[n][L - 1];
        }
    }
};

/// \f$q \leftarrow c_n - r^2 q\f$ for \f$n\f$ from \p hi down to \p lo, in \p J limbs (fixed point, unit
/// \f$2^{-64J}\f$; \p r2 the leading \p J limbs of \f$r^2\f$).
template <std::size_t J> Big<J> horner(Big<J> q, const Big<J>& r2, const std::array<Big<J>, 16>& c, std::size_t hi, std::size_t lo)
{
    for (std::size_t n = hi + 1; n-- > lo;) q = sub(c[n], mulhi(r2, q));
    return q;
}

/// The leading \p J limbs of \p a.
template <std::size_t J, std::size_t N> Big<J> leading(const Big<N>& a)
{
    Big<J> r{};
    for (std::size_t i = 0; i < J; ++i) r[i] = a[N - J + i];
    return r;
}

/// \f$\operatorname{atan2}(y, x)\f$ in the first quadrant in fixed point, for mp50 and float128: \p th in units
/// of \f$U = 2^{-64L}\f$ within 3.2 U, or false for arguments outside this path (the caller then takes
/// another route). \f$L\f$ is 4 and 3 limbs for mp50 and float128 in the formats AtanFormat, 3 and 2 in
/// the short formats AtanFormatMp50Short and AtanFormatF128Short.
///
/// Taken for finite \f$x, y > 0\f$ (normal, for float128) whose binary exponents differ by at most
/// F::max_d: 40 (so \f$\theta \ge 2^{-41}\f$) in AtanFormat; the short formats take up to 7 (float128) and
/// 8 (mp50), and also \f$9 \le d \le\f$ F::far_d with \f$k = 0\f$ (AtanFormatF128Short, AtanFormatMp50Short). With \f$X \ge Y\f$ (else \f$\theta = \pi/2 - \operatorname{atan2}(x, y)\f$), the nearest
/// \f$t_k = k/128\f$ to \f$Y/X\f$ and \f$X = M_x 2^{d} 2^{e_y - P + 1}\f$, \f$Y = M_y 2^{e_y - P + 1}\f$, the integers
/// \f$\nu = 128 M_y - k M_x 2^{d}\f$ and \f$\delta = 128 M_x 2^{d} + k M_y\f$ are exact (\f$L\f$ limbs) and
/// \f$r = \nu/\delta\f$, \f$|r| \le 2^{-8}(1 + 2^{-60})\f$, as in atan2_q1(). Then:
/// - \f$Q \approx |r|/U\f$: long double quotients of the exact remainder \f$2^{64L}|\nu| - \delta Q\f$,
///   about 62 bits each, until the correction is below one unit: \f$|Q - |r|/U| < 1.01\f$.
/// - \f$\arctan |r| = |r|\,(1 - r^2 q_1)\f$, \f$q_n = \frac{1}{2n+1} - r^2 q_{n+1}\f$ from \f$q_{N} = \frac{1}{2N+1}\f$
///   (\f$N\f$ = 15, 11 and 7): all terms positive, truncation \f$|r|^{2N+3}/(2N+3) < 2^{-8} U\f$. Each product is
///   floored (1 U), each table entry floored or rounded (1 U, 0.5 U); an error in \f$q_{n+1}\f$ is damped by
///   \f$r^2 < 2^{-16}\f$, in \f$r^2\f$ weighed by \f$q_{n+1} \le 1/3\f$: \f$q_n\f$ within 2.5 U, \f$r^2 q_1\f$ within
///   1.4 U, \f$|r|\,r^2q_1\f$ within 1.01 U, \f$\arctan |r|\f$ within 2.02 U; with \f$\arctan t_k\f$ and \f$\pi/2\f$
///   (0.5 U each) the angle is within 3.1 U; we state 3.2 U (tested against a 100-digit reference,
///   tests/test_scalar_math.cpp).
/// - The terms of high order need fewer limbs: \f$q_n\f$ enters the angle multiplied by
///   \f$|r|^{2n+1} \le 2^{-8(2n+1)}\f$, so \f$q_n\f$ for \f$n \ge\f$ 8 (mp50; 4 for float128) is kept in two limbs
///   (unit \f$2^{-128}\f$, its error then below \f$2^{-6}\f$ U in the angle), for \f$n \ge 4\f$ (mp50) in three.
///   In the two-limb float128 format \f$q_n\f$, \f$n \ge 4\f$, is kept in one limb (AtanFormatF128Short); the
///   three-limb mp50 format splits as the three-limb float128 one (AtanFormatMp50Short).
/// - round_fixed() then rounds it: the bits below the leading \f$P\f$, at least F::min_guard of them
///   (\f$64L - 41 - P\f$: 47 for mp50, 38 for float128; 12 in the short formats), decide unless they lie
///   within 8 U of the midpoint.
template <class S, class F = AtanFormat<S>> bool atan2_fixed(const S& y, const S& x, Big<F::L + 1>& th)
{
    constexpr std::size_t L = F::L;
    static const AtanTables<L> tables;
    Unpacked<F::SL> ux{}, uy{};
    if (!F::unpack(x, ux) || !F::unpack(y, uy)) return false;
    const bool swapped = uy.e > ux.e || (uy.e == ux.e && cmp(uy.m, ux.m) > 0);
    if (swapped) std::swap(ux, uy);
    const int d = ux.e - uy.e;
    u64 k = 0;
    bool r_neg = false;
    Big<L> den{};
    Big<2 * L> A{};  // |nu| 2^(64L), r = nu / den
    if (d <= F::max_d) {
        const Big<L> Xs = shl<L>(ux.m, d), Ys = resize<L>(uy.m);
        const long double t = to_ld(Ys) / to_ld(Xs);  // Y / X in [0, 1]
        k = static_cast<u64>(t * 128 + 0.5L);
        const Big<L> kX = resize<L>(mul(Xs, Big<1>{k})), kY = resize<L>(mul(Ys, Big<1>{k}));  // below 2^(P + 48)
        const Big<L> nu = sub(shl<L>(Ys, 7), kX);
        den = add(shl<L>(Xs, 7), kY);
        r_neg = negative(nu);
        A = shl<2 * L>(r_neg ? neg(nu) : nu, static_cast<int>(64 * L));
    } else if (d >= 9 && d <= F::far_d) {  // k = 0 and r = Y/X = M_y / (M_x 2^d), below 2^(1 - d) <= 2^-8
        den = resize<L>(ux.m);
        A = shl<2 * L>(uy.m, static_cast<int>(64 * L) - d);
    } else {
        return false;
    }
    const long double inv_den = 1.0L / to_ld(den);
    Big<L> Q{};
    Big<2 * L> rem = A;  // A - den Q, exact, updated by each correction
    bool converged = false;
    for (int it = 0; it < 8 && !converged; ++it) {
        const long double c = to_ld_signed(rem) * inv_den;
        if (c > -1 && c < 1) {
            converged = true;
            break;
        }
        // The correction: floor(|c|) = m 2^s, m the 64-bit significand (shifted down when s < 0); Q
        // moves by it and the remainder by den times it, exactly.
        const LdParts p = ld_parts(c);
        const u64 m = p.s >= 0 ? p.m : (p.s <= -64 ? 0 : p.m >> -p.s);
        const int sh = p.s >= 0 ? p.s : 0;
        const Big<L> cq = shl<L>(Big<1>{m}, sh);
        const Big<2 * L> cr = shl<2 * L>(mul(den, Big<1>{m}), sh);
        Q = p.neg ? sub(Q, cq) : add(Q, cq);
        rem = p.neg ? add(rem, cr) : sub(rem, cr);
    }
    if (!converged) return false;
    const Big<L> r2 = mulhi(Q, Q);
    Big<L> q{};
    if constexpr (L == 2) {
        const Big<1> q1 = horner(tables.inv_odd1[F::top], leading<1>(r2), tables.inv_odd1, F::top - 1, F::one_limb_low);
        q = horner(Big<2>{0, q1[0]}, r2, tables.inv_odd, F::one_limb_low - 1, 1);
    } else {
        const Big<2> q2 = horner(tables.inv_odd2[F::top], leading<2>(r2), tables.inv_odd2, F::top - 1, F::two_limb_low);
        if constexpr (L == 4) {
            const Big<3> q3 = horner(Big<3>{0, q2[0], q2[1]}, leading<3>(r2), tables.inv_odd3, F::two_limb_low - 1, F::three_limb_low);
            q = horner(Big<4>{0, q3[0], q3[1], q3[2]}, r2, tables.inv_odd, F::three_limb_low - 1, 1);
        } else {
            q = horner(Big<3>{0, q2[0], q2[1]}, r2, tables.inv_odd, F::two_limb_low - 1, 1);
        }
    }
    const Big<L + 1> ar = resize<L + 1>(sub(Q, mulhi(Q, mulhi(r2, q))));
    th = r_neg ? sub(tables.atan_k[k], ar) : add(tables.atan_k[k], ar);
    if (swapped) th = sub(tables.half_pi, th);
    return true;
}

/// \p th (units of \f$2^{-64L}\f$, within 3.2 of the angle) rounded to nearest in \p S, or false where its
/// leading \f$P\f$ bits leave fewer than F::min_guard below them or the bits below lie within 8 units
/// of the midpoint (Ziv's test: over twice the error bound, so a true result is the correctly rounded
/// angle).
template <class S, class F = AtanFormat<S>> bool round_fixed(const Big<F::L + 1>& th, S& result)
{
    constexpr std::size_t N = F::L + 1;
    int lead = -1;
    for (std::size_t i = N; i-- > 0;)
        if (th[i] != 0) {
            lead = static_cast<int>(64 * i) + 63 - __builtin_clzll(th[i]);
            break;
        }
    const int sh = lead - (F::P - 1);  // bits below the significand
    if (sh < F::min_guard) return false;
    Big<N> tail = th;
    {
        const std::size_t full = static_cast<std::size_t>(sh / 64);
        for (std::size_t i = full + 1; i < N; ++i) tail[i] = 0;
        if (full < N) tail[full] &= (u64{1} << (sh % 64)) - 1;
    }
    const Big<N> off = sub(tail, shl<N>(Big<1>{1}, sh - 1));  // tail minus half an ulp
    Big<N> margin{};
    margin[0] = 8;
    if (cmp(negative(off) ? neg(off) : off, margin) <= 0) return false;
    Big<F::SL> sig{};
    for (std::size_t i = 0; i < F::SL; ++i) sig[i] = bits64(th, sh + static_cast<int>(64 * i));
    constexpr int top_bits = F::P - 64 * static_cast<int>(F::SL - 1);  // significant bits in the top limb
    sig[F::SL - 1] &= (u64{1} << top_bits) - 1;
    int e = lead - static_cast<int>(64 * F::L);
    if (!negative(off)) {
        Big<F::SL> one{};
        one[0] = 1;
        sig = add(sig, one);
        if (sig[F::SL - 1] >> top_bits != 0) {  // 2^P
            sig = Big<F::SL>{};
            sig[F::SL - 1] = u64{1} << (top_bits - 1);
            ++e;
        }
    }
    result = F::pack(sig, e);
    return true;
}

/// \f$\operatorname{atan2}(y, x)\f$ in the first quadrant for mp50 and float128, correctly rounded
/// (atan2_fixed(), then round_fixed()), or false when that path does not decide it. The short format
/// first (AtanShort: AtanFormatF128Short, AtanFormatMp50Short), then, where it does not apply or decide,
/// the longer one (AtanFormat): both results are the correctly rounded angle, so the same bits.
template <class S> [[gnu::noinline]] bool atan2_rn(const S& y, const S& x, S& result)
{
    {
        using F = typename AtanShort<S>::type;
        Big<F::L + 1> th{};
        if (atan2_fixed<S, F>(y, x, th) && round_fixed<S, F>(th, result)) return true;
    }
    Big<AtanFormat<S>::L + 1> th{};
    return atan2_fixed(y, x, th) && round_fixed(th, result);
}

} // namespace shockchain::detail::limbs
