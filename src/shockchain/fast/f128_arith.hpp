#pragma once
/// \file
/// IEEE binary128 arithmetic on `__float128` with libgcc's results bit for bit, faster on the common
/// case (src/shockchain/fast/f128_arith.cpp): part of the fast backend. With SHOCKCHAIN_FAST_F128 (off by
/// default) the linker sends the compilers' calls of `__addtf3`, `__subtf3`, `__multf3` and the
/// comparisons here, so every float128 operation of the binary goes through these functions; they are
/// declared here for the tests. The inline halves() and from_halves() move a `__float128` to and from
/// two 64-bit integers.

#include <array>
#include <bit>
#include <cstdint>
#include <cstring>
#ifdef __SSE2__
#include <emmintrin.h>
#endif

/// libgcc's routines, reachable under the linker's `--wrap` as `__real___*` (only with
/// SHOCKCHAIN_FAST_F128; f128_arith.cpp hands them what its fast path does not take), and our wrapped
/// comparisons (`__wrap___*`, for the tests). The comparisons return libgcc's CMPtype, a machine word on
/// x86-64 (the callers test all of `%rax`), hence long.
extern "C" {
__float128 __real___addtf3(__float128, __float128);
__float128 __real___subtf3(__float128, __float128);
__float128 __real___multf3(__float128, __float128);
long __real___eqtf2(__float128, __float128);
long __real___netf2(__float128, __float128);
long __real___lttf2(__float128, __float128);
long __real___letf2(__float128, __float128);
long __real___gttf2(__float128, __float128);
long __real___getf2(__float128, __float128);
long __wrap___eqtf2(__float128, __float128);
long __wrap___netf2(__float128, __float128);
long __wrap___lttf2(__float128, __float128);
long __wrap___letf2(__float128, __float128);
long __wrap___gttf2(__float128, __float128);
long __wrap___getf2(__float128, __float128);
}

namespace shockchain::f128_arith {

/// The two 64-bit halves of the bits of \p x, low first. Register to register where SSE2 is there:
/// through memory, the halves stored one by one and loaded as one 128-bit value (from_halves()) miss the
/// store forwarding, which costs more than a soft-float multiplication.
inline std::array<std::uint64_t, 2> halves(__float128 x)
{
#ifdef __SSE2__
    const __m128i v = std::bit_cast<__m128i>(x);
    return {static_cast<std::uint64_t>(_mm_cvtsi128_si64(v)),
            static_cast<std::uint64_t>(_mm_cvtsi128_si64(_mm_unpackhi_epi64(v, v)))};
#else
    std::array<std::uint64_t, 2> b;
    std::memcpy(b.data(), &x, sizeof x);
    return b;
#endif
}

/// The `__float128` whose bits are \p lo (low half) and \p hi, as halves().
inline __float128 from_halves(std::uint64_t lo, std::uint64_t hi)
{
#ifdef __SSE2__
    const __m128i l = _mm_cvtsi64_si128(static_cast<long long>(lo)), h = _mm_cvtsi64_si128(static_cast<long long>(hi));
    return std::bit_cast<__float128>(_mm_unpacklo_epi64(l, h));
#else
    const std::array<std::uint64_t, 2> b{lo, hi};
    __float128 x;
    std::memcpy(&x, b.data(), sizeof x);
    return x;
#endif
}

/// \f$\mathrm{RN}(x + y)\f$ as IEEE 754 (libgcc's `__addtf3` outside the fast path).
__float128 add(__float128 x, __float128 y);
/// \f$\mathrm{RN}(x - y)\f$ as IEEE 754 (libgcc's `__subtf3` outside the fast path).
__float128 sub(__float128 x, __float128 y);
/// \f$\mathrm{RN}(xy)\f$ as IEEE 754 (libgcc's `__multf3` outside the fast path).
__float128 mul(__float128 x, __float128 y);
/// The sign of \f$x - y\f$ (-1, 0, 1; \f$+0 = -0\f$), or \p unordered if either is a NaN.
int cmp(__float128 x, __float128 y, int unordered);

} // namespace shockchain::f128_arith
