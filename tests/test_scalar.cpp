/// \file
/// src/shockchain/scalar.hpp: sqrt_rn(), the square root of every scalar type, must be correctly rounded to
/// nearest (IEEE 754's requirement of sqrt), against a 100-digit reference: std::sqrt for double and
/// long double, glibc's sqrtf128 for float128 (not libquadmath's sqrtq, which misrounds about a quarter
/// of random arguments), Boost's sqrt for mp50. Every result of the contact law rests on it (eqs. (3),
/// (9), (14), (15)), and tests/support/bounds.hpp counts it as one rounding, u = eps/2.
#include "support/reference.hpp"

#include <random>
#include <type_traits>

using namespace shockchain;
using namespace shockchain::test;
using shockchain::Scalars;

namespace {
/// Arguments that reach every branch: random significands over a wide exponent range, exact squares
/// (whose root is exactly representable), values next to 1 and to powers of two, subnormals.
template <class S> std::vector<S> sqrt_arguments()
{
    std::mt19937_64 g(20111214);
    std::uniform_real_distribution<double> U(0.5, 1.0);
    std::vector<S> xs;
    using std::ldexp;
    for (int i = 0; i < 4000; ++i) {
        const S m = S(U(g)) + S(U(g)) * eps<S>() * S(1024);  // the top and the bottom bits set
        xs.push_back(ldexp(m, i % 200 - 100));
        // Every bit random: four 53-bit pieces cover the 64, 113 and 166 bits of long double, float128, mp50.
        const S full = S(U(g)) + ldexp(S(U(g)), -53) + ldexp(S(U(g)), -106) + ldexp(S(U(g)), -159);
        xs.push_back(ldexp(full, i % 200 - 100));
        xs.push_back(m * m);              // root m exact
        xs.push_back(ldexp(S(1), i % 61 - 30) * (S(1) + S(i) * eps<S>()));  // powers of two and neighbours
        xs.push_back(S(1) - S(i) * eps<S>());
        // Subnormals (a separate path in a software square root such as sqrtf128's) and the smallest
        // normals. Not for mp50: it has no subnormals, and its smallest normal is below the range of the
        // 100-digit reference's gaps.
        if constexpr (!std::is_same_v<S, mp50>) {
            xs.push_back(std::numeric_limits<S>::denorm_min() * S(i % 1000 + 1) * S(U(g)));
            xs.push_back(std::numeric_limits<S>::min() * (S(1) + S(U(g))));
        }
    }
    return xs;
}
} // namespace

TEMPLATE_LIST_TEST_CASE("sqrt_rn is the correctly rounded sqrt", "[unit]", Scalars)
{
    // The oracle: sqrt at 100 digits, and correct rounding as its definition, |sqrt_rn(x) - sqrt(x)| <=
    // ulp/2 with the difference taken in Ref (exact; a tie is impossible, and converting the reference
    // to S is not an oracle: Boost's conversion to float128 misrounds near midpoints). Not the library
    // sqrt either: libquadmath's sqrtq (Boost's float128 sqrt) is not correctly rounded (off by one ulp
    // in about a quarter of random arguments, up to 0.75 ulp), which is why sqrt_rn() does not call it.
    using S = TestType;
    std::size_t misrounded = 0;
    for (const S& x : sqrt_arguments<S>()) {
        const S a = sqrt_rn(x);
        const Ref r = sqrt(to_ref(x));
        // a = m 2^e, m in [1/2, 1): the numbers above a are 2^(e - digits) apart, those below too, or
        // half that when a is a power of two (m = 1/2); a is RN(r) iff r lies within half a gap of a.
        int e = 0;
        using std::frexp;
        const bool power_of_two = frexp(a, &e) == S(0.5);
        const Ref half_gap_above = ldexp(Ref(1), e - std::numeric_limits<S>::digits - 1);
        const Ref half_gap_below = power_of_two ? half_gap_above / 2 : half_gap_above;
        const Ref d = to_ref(a) - r;  // > 0: r below a
        if (d > half_gap_below || -d > half_gap_above) ++misrounded;
    }
    CHECK(misrounded == 0);
    CHECK(sqrt_rn(S(0)) == S(0));
    CHECK(sqrt_rn(S(4)) == S(2));
    CHECK(!is_finite(sqrt_rn(-S(1))));
    CHECK(!is_finite(sqrt_rn(std::numeric_limits<S>::infinity())));
}
