/// \file
/// src/shockchain/scalar_math.hpp: the hot-path helpers of the extended scalar types.
///
/// sqrt_rn() must be bitwise the correctly rounded square root that `sqrt` returns for every scalar;
/// atan2_q1() must be, for mp50, within \f$u(1 + 2^{-25})\f$ of atan2 (u = eps/2, against a 100-digit
/// reference), inside the 2 u that the rounding bound of eq. (15)'s bracket allows for \f$\theta\f$
/// (tests/support/bounds.hpp), and atan2 itself for the other types. The comparison helpers must agree
/// with the operators, NaN included.
#include "shockchain/scalar_math.hpp"

#include "support/reference.hpp"

#include <random>

using namespace shockchain;
using namespace shockchain::test;
using shockchain::Scalars;

namespace {
/// Arguments that reach every branch: random significands over a wide exponent range, exact squares
/// (whose root is exactly representable), values next to 1 and to powers of two.
template <class S> std::vector<S> sqrt_arguments()
{
    std::mt19937_64 g(20111214);
    std::uniform_real_distribution<double> U(0.5, 1.0);
    std::vector<S> xs;
    using std::ldexp;
    for (int i = 0; i < 4000; ++i) {
        const S m = S(U(g)) + S(U(g)) * eps<S>() * S(1024);  // full-precision significands
        xs.push_back(ldexp(m, i % 200 - 100));
        xs.push_back(m * m);              // root m exact
        xs.push_back(ldexp(S(1), i % 61 - 30) * (S(1) + S(i) * eps<S>()));  // powers of two and neighbours
        xs.push_back(S(1) - S(i) * eps<S>());
    }
    return xs;
}
} // namespace

TEMPLATE_LIST_TEST_CASE("sqrt_rn is bitwise the correctly rounded sqrt", "[unit]", Scalars)
{
    using S = TestType;
    using std::sqrt;
    std::size_t mismatches = 0;
    for (const S& x : sqrt_arguments<S>()) {
        const S a = sqrt_rn(x), b = sqrt(x);
        if (!(a == b)) ++mismatches;
    }
    CHECK(mismatches == 0);
    CHECK(sqrt_rn(S(0)) == S(0));
    CHECK(sqrt_rn(S(4)) == S(2));
    CHECK(!is_finite(sqrt_rn(-S(1))));
    CHECK(!is_finite(sqrt_rn(std::numeric_limits<S>::infinity())));
}

TEMPLATE_LIST_TEST_CASE("atan2_q1 is within u(1 + 2^-25) of atan2 at 100 digits in the first quadrant (mp50)", "[unit]", Scalars)
{
    using S = TestType;
    std::mt19937_64 g(42);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    Ref worst = 0;
    const Ref u = to_ref(eps<S>()) / 2;
    std::size_t differs_from_atan2 = 0;
    for (int i = 0; i < 3000; ++i) {
        S y = S(U(g)), x = S(U(g));
        if (i % 3 == 1) {  // on the unit circle, as on the unloading branch: x = sqrt((1 - s)(1 + s))
            x = S(U(g));
            y = sqrt_rn((S(1) - x) * (S(1) + x));
        }
        if (i % 3 == 2) y *= S(1e-4);  // small angles (the k = 0 entry of the table)
        using std::atan2;
        const S a = atan2_q1(y, x);
        if (!(a == atan2(y, x))) ++differs_from_atan2;
        const Ref r = atan2(to_ref(y), to_ref(x));
        using std::abs;
        const Ref err = abs(to_ref(a) - r) / (r * u);
        if (err > worst) worst = err;
    }
    INFO("worst error " << static_cast<double>(worst) << " u");
    if constexpr (std::is_same_v<S, mp50>) {
        // The final rounding (u) plus the working-precision error (below u 2^-25, derivation in
        // scalar_math.hpp): tighter than the 2 u that tests/support/bounds.hpp allows theta().
        CHECK(worst <= 1 + std::ldexp(1.0, -25));
        CHECK(differs_from_atan2 > 0);  // the route is really another one
    } else {
        CHECK(differs_from_atan2 == 0);  // atan2 itself
    }
    CHECK(atan2_q1(S(0), S(1)) == S(0));
    CHECK(atan2_q1(S(1), S(0)) == pi<S>() / S(2));
}

TEMPLATE_LIST_TEST_CASE("comparison helpers agree with the operators, NaN included", "[unit]", Scalars)
{
    using S = TestType;
    const S nan = std::numeric_limits<S>::quiet_NaN();
    const S vals[] = {-S(1), S(0), eps<S>(), S(1), std::numeric_limits<S>::infinity(), nan};
    for (const S& a : vals) {
        CHECK(positive(a) == (a > S(0)));
        for (const S& b : vals) {
            CHECK(lt(a, b) == (a < b));
            CHECK(le(a, b) == (a <= b));
            CHECK(gt(a, b) == (a > b));
            CHECK(ge(a, b) == (a >= b));
        }
    }
}
