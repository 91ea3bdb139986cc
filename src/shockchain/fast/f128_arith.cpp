/// \file
/// IEEE binary128 addition, subtraction, multiplication and comparisons for the float128 runs: the
/// routines g++ and clang call for `__float128` arithmetic (`__addtf3`, `__subtf3`, `__multf3`, and
/// `__eqtf2` ... `__getf2`), replaced in our binaries through the linker's `--wrap` (CMakeLists.txt,
/// option SHOCKCHAIN_FAST_F128, off by default: it changes every float128 operation of the binary).
/// libgcc's soft-float routines handle every case generically and raise the IEEE exception flags, which
/// no code of ours reads. These take the common case, finite normal operands with a normal result (and
/// zeros), in a few integer operations, and hand every other case (NaN, infinity, subnormal operand or result, overflow) to
/// libgcc's routine (`__real___multf3` and so on). The results are those of IEEE 754 round to nearest
/// even, the rounding mode of every run, so they are libgcc's bit for bit; only the exception flags
/// differ (not raised on the fast path). tests/fast/test_f128_arith.cpp compares every routine with
/// libgcc's on random operands of every exponent distance and on the edge cases of rounding;
/// docs/PERFORMANCE.md has the measured effect.

#include "shockchain/fast/f128_arith.hpp"

#include <cstdint>

namespace shockchain::f128_arith {
namespace {

using u64 = std::uint64_t;
__extension__ typedef unsigned __int128 u128;  // GNU extension; __extension__ for -Wpedantic

constexpr u128 sign_bit = u128(1) << 127;
constexpr u128 hidden = u128(1) << 112;     // the implicit leading bit of a normal significand
constexpr u128 frac_mask = hidden - 1;       // the 112 stored fraction bits
constexpr int max_biased = 0x7ffe;           // largest biased exponent of a finite value
constexpr int bias = 16383;

u128 bits(__float128 x)
{
    const auto h = halves(x);
    return (static_cast<u128>(h[1]) << 64) | h[0];
}

__float128 value(u128 b) { return from_halves(static_cast<u64>(b), static_cast<u64>(b >> 64)); }

int biased_exponent(u128 b) { return static_cast<int>((b >> 112) & 0x7fff); }
bool is_zero(u128 b) { return (b << 1) == 0; }
bool is_normal(int e) { return static_cast<unsigned>(e - 1) < static_cast<unsigned>(max_biased); }

/// Index of the leading set bit of \p x != 0.
int leading_bit(u128 x)
{
    const u64 hi = static_cast<u64>(x >> 64);
    return hi != 0 ? 127 - __builtin_clzll(hi) : 63 - __builtin_clzll(static_cast<u64>(x));
}

/// \f$\mathrm{RN}(a + b)\f$ of two finite values given as bits, or false where the result or an operand
/// is outside the fast path (subnormal, or an overflow). Magnitudes aligned with three extra bits
/// (guard, round, sticky), which suffice for a correctly rounded sum or difference: a sum shifts right by
/// at most one place, and a difference shifts left by more than one only when the exponents differ by at
/// most one, when the alignment lost no bit.
[[gnu::always_inline]] inline bool add_bits(u128 a, u128 b, u128& r)
{
    const int ea = biased_exponent(a), eb = biased_exponent(b);
    if ((is_zero(a) && eb != 0x7fff) || (is_zero(b) && ea != 0x7fff)) {  // a zero and a finite value
        if (is_zero(a) && is_zero(b)) r = a & b & sign_bit;  // -0 only for (-0) + (-0)
        else r = is_zero(a) ? b : a;                          // x + 0 = x, exactly, subnormal x too
        return true;
    }
    if (!is_normal(ea) || !is_normal(eb)) return false;
    // |a| >= |b| from here. Selects rather than branches: with operands of mixed signs and sizes, as in
    // the contact law, a branch on the order or on the signs is mispredicted often enough to cost more
    // than the arithmetic.
    const bool swap = (a & ~sign_bit) < (b & ~sign_bit);
    const u128 big = swap ? b : a, small = swap ? a : b;
    const int e_big = swap ? eb : ea, e_small = swap ? ea : eb;
    const u128 ma = ((big & frac_mask) | hidden) << 3, mb0 = ((small & frac_mask) | hidden) << 3;  // 116 bits
    // Aligned, the bits shifted out kept as a sticky bit; from 116 places on only that bit is left.
    const int d = e_big - e_small < 116 ? e_big - e_small : 116;
    const u128 mb = (mb0 >> d) | ((mb0 & ((u128(1) << d) - 1)) != 0 ? 1 : 0);
    // Same signs: the sum, renormalised by one place on a carry. Opposite: the difference, shifted up
    // to its leading bit (at most one place unless d <= 1, when no bit was lost).
    const bool same = ((a ^ b) & sign_bit) == 0;
    const u128 sum = ma + mb, dif = ma - mb;
    const bool carry = (sum >> 116) != 0;
    if (!same && dif == 0) {  // exact cancellation: +0 in round to nearest
        r = 0;
        return true;
    }
    const int up = same ? 0 : 115 - leading_bit(dif | 1);  // dif | 1: dif is 0 for a + a
    u128 m = same ? (carry ? (sum >> 1) | (sum & 1) : sum) : dif << up;
    int e = same ? e_big + (carry ? 1 : 0) : e_big - up;
    if (e < 1) return false;
    const u128 low = m & 7;
    u128 sig = m >> 3;
    sig += (low > 4) | ((low == 4) & ((sig & 1) != 0));
    if ((sig >> 113) != 0) {
        sig >>= 1;
        ++e;
    }
    if (e > max_biased) return false;
    r = (big & sign_bit) | (static_cast<u128>(e) << 112) | (sig & frac_mask);
    return true;
}

/// \f$\mathrm{RN}(ab)\f$ of two values given as bits, or false outside the fast path.
[[gnu::always_inline]] inline bool mul_bits(u128 a, u128 b, u128& r)
{
    const int ea = biased_exponent(a), eb = biased_exponent(b);
    const u128 sign = (a ^ b) & sign_bit;
    if ((is_zero(a) && eb != 0x7fff) || (is_zero(b) && ea != 0x7fff)) {  // 0 times a finite value
        r = sign;
        return true;
    }
    if (!is_normal(ea) || !is_normal(eb)) return false;
    const u128 ma = (a & frac_mask) | hidden, mb = (b & frac_mask) | hidden;
    const u64 al = static_cast<u64>(ma), ah = static_cast<u64>(ma >> 64);  // ah < 2^49
    const u64 bl = static_cast<u64>(mb), bh = static_cast<u64>(mb >> 64);
    // The 226-bit product P = p_hi 2^128 + p_lo, exactly (each partial product below 2^128).
    const u128 lo = static_cast<u128>(al) * bl;
    const u128 mid = static_cast<u128>(ah) * bl + static_cast<u128>(al) * bh;  // below 2^114
    const u128 p_lo = lo + (mid << 64);
    const u128 p_hi = static_cast<u128>(ah) * bh + (mid >> 64) + (p_lo < lo ? 1 : 0);
    const int top = static_cast<int>(p_hi >> 97);  // P >= 2^225: keep P >> 113, else P >> 112
    // Constant shifts and a select (a variable shift of 128 bits is a branch or several instructions).
    u128 sig = top != 0 ? (p_hi << 15) | (p_lo >> 113) : (p_hi << 16) | (p_lo >> 112);
    const u128 round_bit = (top != 0 ? p_lo >> 112 : p_lo >> 111) & 1;
    const bool sticky = (p_lo & (top != 0 ? (u128(1) << 112) - 1 : (u128(1) << 111) - 1)) != 0;
    int e = ea + eb - bias + top;
    if (e < 1) return false;  // subnormal or underflow: rounded at lower precision
    if (round_bit != 0 && (sticky || (sig & 1) != 0)) ++sig;
    if ((sig >> 113) != 0) {
        sig >>= 1;
        ++e;
    }
    if (e > max_biased) return false;
    r = sign | (static_cast<u128>(e) << 112) | (sig & frac_mask);
    return true;
}

/// Three-way comparison of two non-NaN values: -1, 0, 1 (\f$+0 = -0\f$).
int compare(u128 a, u128 b)
{
    if (is_zero(a) && is_zero(b)) return 0;
    const bool na = (a & sign_bit) != 0, nb = (b & sign_bit) != 0;
    if (na != nb) return na ? -1 : 1;
    const u128 ma = a & ~sign_bit, mb = b & ~sign_bit;
    const int c = ma < mb ? -1 : (ma > mb ? 1 : 0);
    return na ? -c : c;
}

bool is_nan(u128 b) { return (b & ~sign_bit) > (u128(0x7fff) << 112); }

} // namespace

__float128 add(__float128 x, __float128 y)
{
    u128 r;
    return add_bits(bits(x), bits(y), r) ? value(r) : __real___addtf3(x, y);
}

__float128 sub(__float128 x, __float128 y)
{
    const u128 b = bits(y);
    u128 r;
    return !is_nan(b) && add_bits(bits(x), b ^ sign_bit, r) ? value(r) : __real___subtf3(x, y);
}

__float128 mul(__float128 x, __float128 y)
{
    u128 r;
    return mul_bits(bits(x), bits(y), r) ? value(r) : __real___multf3(x, y);
}

int cmp(__float128 x, __float128 y, int unordered)
{
    const u128 a = bits(x), b = bits(y);
    return is_nan(a) || is_nan(b) ? unordered : compare(a, b);
}

} // namespace shockchain::f128_arith

namespace fa = shockchain::f128_arith;

// The wrapped symbols (`--wrap=__multf3` sends every call of __multf3 here). The comparisons return what
// libgcc's do for the way compilers use them: the sign of a - b, and for an unordered pair a value that
// makes the tested relation false (==, <, <=, >, >=) or true (!=). Their return type is libgcc's CMPtype,
// a machine word on x86-64 (the callers test all of %rax), hence long.
extern "C" {
__float128 __wrap___addtf3(__float128 x, __float128 y) { return fa::add(x, y); }
__float128 __wrap___subtf3(__float128 x, __float128 y) { return fa::sub(x, y); }
__float128 __wrap___multf3(__float128 x, __float128 y) { return fa::mul(x, y); }
long __wrap___eqtf2(__float128 x, __float128 y) { return fa::cmp(x, y, 1); }
long __wrap___netf2(__float128 x, __float128 y) { return fa::cmp(x, y, 1); }
long __wrap___lttf2(__float128 x, __float128 y) { return fa::cmp(x, y, 2); }
long __wrap___letf2(__float128 x, __float128 y) { return fa::cmp(x, y, 2); }
long __wrap___gttf2(__float128 x, __float128 y) { return fa::cmp(x, y, -2); }
long __wrap___getf2(__float128 x, __float128 y) { return fa::cmp(x, y, -2); }
}
