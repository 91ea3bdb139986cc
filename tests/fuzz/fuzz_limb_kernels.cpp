/// libFuzzer target: the limb kernels of src/shockchain/limb_kernels.hpp on arbitrary bit patterns.
/// The first byte picks the type and the function; the rest are the operands' bits: float128 from its
/// 16 raw bytes (any pattern: zeros, subnormals, infinities, NaNs), mp50 from 168 significand bits and
/// an exponent in [-300, 300].
/// Properties, against sqrt and atan2 at 100 digits (exact differences): sqrt_rn() is correctly rounded
/// for every finite positive argument and agrees with the library sqrt on the others (zero, negative,
/// infinite, NaN); where the fixed-point atan2 (limbs::atan2_rn()) decides, it is correctly rounded;
/// atan2_q1() is within the bound of its route, u(1 + 2^-25) for mp50 and 3 u (bounds::atan2_u) for
/// float128, where the angle is in the normal range. And (op 4) the float128 addition, subtraction,
/// multiplication and comparisons of src/shockchain/f128_arith.cpp give libgcc's results bit for bit
/// on any two bit patterns (tests/support/f128_agreement.hpp). Op 5 is op 1 with the second operand's
/// biased exponent set to the first's plus a signed byte (-128 to 127): arbitrary bits seldom have
/// exponents that close, and those are the domain of the two-limb float128 atan2
/// (limbs::AtanFormatF128Short: 0-7 and 9-120 apart).
#include "shockchain/scalar_math.hpp"
#ifdef SHOCKCHAIN_FAST_F128
#include "support/f128_agreement.hpp"
#endif

#include <boost/multiprecision/cpp_int.hpp>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>

using namespace shockchain;
using Ref = mp::number<mp::cpp_bin_float<100>, mp::et_off>;

namespace {
/// a is within half a gap of r (a is RN(r)): the gap below a power of two is half the gap above.
template <class S> bool correctly_rounded(const S& a, const Ref& r)
{
    int e = 0;
    using std::frexp;
    const bool power_of_two = frexp(a, &e) == S(0.5);
    const Ref above = ldexp(Ref(1), e - std::numeric_limits<S>::digits - 1);
    const Ref below = power_of_two ? above / 2 : above;
    const Ref d = Ref(a) - r;
    return d <= below && -d <= above;
}

float128 f128_from(const std::uint8_t* p)
{
    __float128 v;
    std::memcpy(&v, p, sizeof v);
    return float128(v);
}

mp50 mp50_from(const std::uint8_t* p)  // 21 bytes of significand, 2 of exponent
{
    mp::cpp_int m = 1;
    for (int i = 0; i < 21; ++i) m = (m << 8) | p[i];  // 169 bits, the leading one set
    const int e = static_cast<int>((p[21] << 8 | p[22]) % 601) - 300;
    return ldexp(mp50(m), e - 168);  // exact: 169 bits rounded once to 168
}

template <class S> void check_sqrt(const S& x)
{
    using std::sqrt;
    const S a = sqrt_rn(x);
    if (is_finite(x) && x > S(0)) {
        if (!correctly_rounded(a, sqrt(Ref(x)))) std::abort();
    } else {
        const S b = sqrt(x);
        if (!(a == b) && !(std::isnan(to_double(a)) && std::isnan(to_double(b)))) std::abort();
    }
}

template <class S> void check_atan2(S y, S x)
{
    using std::abs;
    y = abs(y);
    x = abs(x);
    if (!is_finite(y) || !is_finite(x) || (y == S(0) && x == S(0))) return;
    const Ref r = atan2(Ref(y), Ref(x));
    S fast;
    if (detail::limbs::atan2_rn(y, x, fast) && !correctly_rounded(fast, r)) std::abort();
    const S a = atan2_q1(y, x);
    if (r < Ref(std::numeric_limits<S>::min()) * 4) return;  // theta below the normal range (float128)
    const Ref u = Ref(eps<S>()) / 2;
    const Ref bound = std::is_same_v<S, mp50> ? u * (1 + ldexp(Ref(1), -25)) : 3 * u;
    if (abs(Ref(a) - r) > bound * r) std::abort();
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    if (size < 1) return 0;
    const std::uint8_t op = data[0] % 6;
    const std::uint8_t* p = data + 1;
    const std::size_t n = size - 1;
    if (op == 0 && n >= 16) check_sqrt(f128_from(p));
    if (op == 1 && n >= 32) check_atan2(f128_from(p), f128_from(p + 16));
    if (op == 2 && n >= 23) check_sqrt(mp50_from(p));
    if (op == 3 && n >= 46) check_atan2(mp50_from(p), mp50_from(p + 23));
    if (op == 5 && n >= 33) {
        std::uint8_t b[32];
        std::memcpy(b, p, sizeof b);
        std::uint16_t ey = 0, ex = 0;  // the biased exponents, bits 112-126 (bytes 14-15, little-endian)
        std::memcpy(&ey, b + 14, 2);
        ey &= 0x7fff;
        const int e = std::clamp(static_cast<int>(ey) + static_cast<std::int8_t>(p[32]), 1, 0x7ffe);
        std::memcpy(&ex, b + 30, 2);
        ex = static_cast<std::uint16_t>((ex & 0x8000) | e);
        std::memcpy(b + 30, &ex, 2);
        check_atan2(f128_from(b), f128_from(b + 16));
    }
#ifdef SHOCKCHAIN_FAST_F128
    if (op == 4 && n >= 32) {
        __float128 x, y;
        std::memcpy(&x, p, sizeof x);
        std::memcpy(&y, p + 16, sizeof y);
        if (test::f128_disagreement(x, y) != nullptr) std::abort();
    }
#endif
    return 0;
}
