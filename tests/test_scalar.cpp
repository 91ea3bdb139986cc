/// \file
/// src/shockchain/scalar_math.hpp: the hot-path helpers of the extended scalar types.
///
/// sqrt_rn() must be the correctly rounded square root for every scalar (against 100 digits);
/// atan2_q1() must be, for mp50, within \f$u(1 + 2^{-25})\f$ of atan2 (u = eps/2, against a 100-digit
/// reference), inside the 2 u that the rounding bound of eq. (15)'s bracket allows for \f$\theta\f$
/// (tests/support/bounds.hpp), and atan2 itself for the other types. The comparison helpers must agree
/// with the operators, NaN included. The mp50 limb kernels (src/shockchain/limb_kernels.hpp) are checked
/// against independent oracles: Boost's exact integer square root for the rounding step and the
/// candidate bound of the square root, and a 100-digit atan2 for the fixed-point angle's stated error
/// (3.2 units of 2^-256) and its correct rounding.
#include "shockchain/scalar_math.hpp"

#include "support/reference.hpp"

#include <boost/multiprecision/cpp_int.hpp>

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
        const S m = S(U(g)) + S(U(g)) * eps<S>() * S(1024);  // full-precision significands
        xs.push_back(ldexp(m, i % 200 - 100));
        xs.push_back(m * m);              // root m exact
        xs.push_back(ldexp(S(1), i % 61 - 30) * (S(1) + S(i) * eps<S>()));  // powers of two and neighbours
        xs.push_back(S(1) - S(i) * eps<S>());
        // Subnormals (float128's are normalised before the limb root; the fuzzer found them misrounded
        // when they went to sqrtq), and the smallest normals. Not for mp50: it has no subnormals, and
        // its smallest normal is below the range of the 100-digit reference's gaps.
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
    // sqrt either: libquadmath's sqrtq is not correctly rounded (off by one ulp in about a quarter of
    // random arguments, up to 0.75 ulp), which sqrt_rn no longer calls for normal arguments.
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

TEMPLATE_LIST_TEST_CASE("atan2_q1 is within u(1 + 2^-25) of atan2 at 100 digits in the first quadrant (mp50 and float128)", "[unit]", Scalars)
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
    if constexpr (std::is_same_v<S, mp50> || std::is_same_v<S, float128>) {
        // The final rounding (u) plus, on mp50's wide route, the working-precision error (below u 2^-25,
        // derivation in scalar_math.hpp); the fast path of both is correctly rounded (within u). Tighter
        // than the 2 u that tests/support/bounds.hpp allows theta().
        CHECK(worst <= 1 + std::ldexp(1.0, -25));
        CHECK(differs_from_atan2 > 0);  // the route is really another one (Boost's mp50 atan2, atan2q)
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
    using L = std::numeric_limits<S>;
    // Both zeros, both infinities, negatives of several magnitudes (their bits order the other way),
    // the smallest subnormal (or, without subnormals, the smallest normal) and the largest value.
    const S tiny = L::has_denorm == std::denorm_present ? L::denorm_min() : L::min();
    const S vals[] = {-S(1), S(0), -S(0), eps<S>(), -eps<S>(), S(1), -S(2), S(2), tiny, -tiny, L::max(), -L::max(),
                      L::infinity(), -L::infinity(), nan, -nan};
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

namespace {
namespace lb = shockchain::detail::limbs;
using mp::cpp_int;

template <std::size_t N> cpp_int to_int(const lb::Big<N>& a)
{
    cpp_int r = 0;
    for (std::size_t i = N; i-- > 0;) r = (r << 64) | cpp_int(a[i]);
    return r;
}
template <std::size_t N> lb::Big<N> from_int(cpp_int v)
{
    lb::Big<N> r{};
    for (auto& l : r) {
        l = static_cast<std::uint64_t>(v & cpp_int(~std::uint64_t{0}));
        v >>= 64;
    }
    return r;
}
/// Radicands of the mp50 square root, \f$2^{334} \le N < 2^{336}\f$, \f$N = M 2^t\f$ as sqrt_mp50() forms them,
/// random and at both ends.
std::vector<cpp_int> radicands()
{
    std::mt19937_64 g(334);
    std::vector<cpp_int> ns;
    const cpp_int lo = cpp_int(1) << 167, hi = (cpp_int(1) << 168) - 1;
    const std::vector<cpp_int> ends{lo, hi, cpp_int(lo + 1), cpp_int(hi - 1)};
    for (const cpp_int& M : ends)
        for (int t : {167, 168}) ns.push_back(M << t);
    for (int i = 0; i < 3000; ++i) {
        cpp_int M = lo;
        for (int l = 0; l < 3; ++l) M |= cpp_int(g()) << (64 * l);
        M &= hi;
        ns.push_back(M << (167 + i % 2));
    }
    return ns;
}
} // namespace

TEST_CASE("mp50 square root: the candidate is within one unit, the rounding step exact from a few units off", "[unit]")
{
    // The oracle: Boost's exact integer square root f = floor(sqrt N); the nearest integer is f + 1 when
    // N - f^2 > f (sqrt N > f + 1/2), else f.
    std::size_t far = 0, wrong = 0;
    for (const cpp_int& n : radicands()) {
        const cpp_int f = mp::sqrt(n);
        const cpp_int nearest = (n - f * f > f) ? f + 1 : f;
        const lb::Big<6> N = from_int<6>(n);
        const cpp_int c = to_int(lb::root_candidate_mp50(N));
        if (c > nearest + 1 || c + 1 < nearest) ++far;  // root_candidate_mp50()'s derived bound: one unit
        for (int off = -3; off <= 3; ++off)  // round_root() from candidates up to 3 units away
            if (to_int(lb::round_root(N, from_int<3>(nearest + off))) != nearest) ++wrong;
    }
    CHECK(far == 0);
    CHECK(wrong == 0);
}

TEST_CASE("float128 square root: the candidate is within one unit of the nearest root", "[unit]")
{
    // As for mp50: 2^224 <= N < 2^226, N = M 2^t, t in {112, 113}; the oracle Boost's integer sqrt.
    std::mt19937_64 g(226);
    const cpp_int lo = cpp_int(1) << 112, hi = (cpp_int(1) << 113) - 1;
    std::vector<cpp_int> ms{lo, hi, cpp_int(lo + 1), cpp_int(hi - 1)};
    for (int i = 0; i < 3000; ++i) ms.push_back((lo | cpp_int(g()) | (cpp_int(g()) << 64)) & hi);
    std::size_t far = 0, wrong = 0, n_checked = 0;
    for (const cpp_int& M : ms)
        for (int t : {112, 113}) {
            const cpp_int n = M << t;
            const cpp_int f = mp::sqrt(n);
            const cpp_int nearest = (n - f * f > f) ? f + 1 : f;
            const lb::Big<4> N = from_int<4>(n);
            const cpp_int c = to_int(lb::root_candidate_f128(N));
            if (c > nearest + 1 || c + 1 < nearest) ++far;
            if (to_int(lb::round_root(N, lb::root_candidate_f128(N))) != nearest) ++wrong;
            ++n_checked;
        }
    CHECK(n_checked == 2 * 3004);
    CHECK(far == 0);
    CHECK(wrong == 0);
}

TEMPLATE_TEST_CASE("limb atan2: the fixed-point angle is within 3.2 units of its last bit, and rounds correctly", "[unit]", mp50, float128)
{
    // Arguments over the whole fast path: both orders (the swap), the unit circle, k = 0 (y/x < 1/256),
    // k = 128 (y = x), and exponent differences up to its limit of 40.
    using S = TestType;
    constexpr std::size_t L = lb::AtanFormat<S>::L;
    std::mt19937_64 g(256);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    const auto full = [&] { return S(U(g)) + ldexp(S(U(g)), -60) + ldexp(S(U(g)), -120); };
    Ref worst = 0;
    std::size_t fast = 0, not_rn = 0, declined = 0;
    const Ref unit = ldexp(Ref(1), -static_cast<int>(64 * L));
    for (int i = 0; i < 6000; ++i) {
        S y = full(), x = full();
        switch (i % 6) {
        case 1: x = S(U(g)); y = sqrt_rn((S(1) - x) * (S(1) + x)); break;
        case 2: y = ldexp(y, -(i % 41)); break;
        case 3: x = ldexp(x, -(i % 41)); break;
        case 4: y = x * ldexp(S(U(g)), -8); break;  // k = 0
        case 5: y = x; break;                        // k = 128, theta = pi/4
        default: break;
        }
        const Ref ref = atan2(to_ref(y), to_ref(x));
        lb::Big<L + 1> th{};
        int ey = 0, ex = 0;
        frexp(y, &ey);
        frexp(x, &ex);
        if (std::abs(ey - ex) > 40) {  // outside the fast path (a random significand far below 1)
            CHECK(!lb::atan2_fixed(y, x, th));
            continue;
        }
        REQUIRE(lb::atan2_fixed(y, x, th));
        using std::abs;
        const Ref err = abs(to_ref(to_int(th)) * unit - ref) / unit;
        if (err > worst) worst = err;
        S r;
        if (lb::round_fixed(th, r)) {
            ++fast;
            // Correct rounding by definition: within half a gap of the reference (not S(ref): Boost's
            // conversion to float128 misrounds near midpoints); theta is never a power of two here.
            int e = 0;
            frexp(r, &e);
            if (abs(to_ref(r) - ref) > ldexp(Ref(1), e - std::numeric_limits<S>::digits - 1)) ++not_rn;
        } else {
            ++declined;
        }
    }
    INFO("worst fixed-point error " << static_cast<double>(worst) << " units; " << declined << " declined");
    CHECK(worst <= Ref("3.2"));
    CHECK(not_rn == 0);
    CHECK(fast + declined >= 5900);
    CHECK(declined <= 1);  // declines need the bits below the significand within 8 units of the midpoint
}

TEMPLATE_TEST_CASE("limb atan2, short formats: within 3.2 units of their last bit, correctly rounded, the bits of the longer format", "[unit]",
                   lb::AtanFormatF128Short, lb::AtanFormatMp50Short)
{
    // Over the whole domain of the short format (float128: 2 limbs, mp50: 3): exponent differences up
    // to max_d (k from the table) and 9..far_d (k = 0, the start of unloading: s << x), in both orders;
    // the unit circle and y = x. Oracles: a 100-digit atan2 for the stated error and for correct
    // rounding, and the longer format (an independent evaluation) for the same bits where both decide.
    using F = TestType;
    using S = std::conditional_t<std::is_base_of_v<lb::AtanFormat<float128>, F>, float128, mp50>;
    constexpr std::size_t L = F::L;
    std::mt19937_64 g(128);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    const auto full = [&] { return S(U(g)) + ldexp(S(U(g)), -60) + ldexp(S(U(g)), -120); };
    const Ref unit = ldexp(Ref(1), -static_cast<int>(64 * L));
    Ref worst = 0;
    std::size_t decided = 0, not_rn = 0, declined = 0, differs = 0, taken = 0, large = 0, large_declined = 0;
    for (int i = 0; i < 6000; ++i) {
        S y = full(), x = full();
        const int d = i % (F::far_d + 1);
        switch (i % 4) {
        case 1: x = S(U(g)); y = sqrt_rn((S(1) - x) * (S(1) + x)); break;
        case 2: y = ldexp(y, -d); break;
        case 3: x = ldexp(x, -d); break;
        default: if (i % 8 == 0) y = x; break;
        }
        int ey = 0, ex = 0;
        frexp(y, &ey);
        frexp(x, &ex);
        const int dist = std::abs(ey - ex);
        lb::Big<L + 1> th{};
        const bool in_domain = dist <= F::max_d || (dist >= 9 && dist <= F::far_d);
        REQUIRE(lb::atan2_fixed<S, F>(y, x, th) == in_domain);
        if (!in_domain) continue;
        ++taken;
        const Ref ref = atan2(to_ref(y), to_ref(x));
        using std::abs;
        const Ref err = abs(to_ref(to_int(th)) * unit - ref) / unit;
        if (err > worst) worst = err;
        const bool is_large = ref >= Ref(1) / 16;
        large += is_large;
        S r;
        if (!lb::round_fixed<S, F>(th, r)) {
            ++declined;
            large_declined += is_large;
            continue;
        }
        ++decided;
        int e = 0;
        frexp(r, &e);
        if (abs(to_ref(r) - ref) > ldexp(Ref(1), e - std::numeric_limits<S>::digits - 1)) ++not_rn;
        lb::Big<lb::AtanFormat<S>::L + 1> th3{};
        S r3;
        if (lb::atan2_fixed(y, x, th3) && lb::round_fixed(th3, r3) && !(r3 == r)) ++differs;
    }
    INFO("worst fixed-point error " << static_cast<double>(worst) << " units; " << declined << " declined of " << taken);
    CHECK(worst <= Ref("3.2"));
    CHECK(not_rn == 0);
    CHECK(differs == 0);
    CHECK(taken >= 5000);  // most of the exponent differences 0..120 are in the domain
    // A decline needs fewer than 12 bits below the significand (an angle below 2^-4: y << x, the
    // unswapped far cases) or those bits within 8 units of the midpoint: 17 of at least 2^12 patterns
    // for an angle of 2^-4 or more, so their declines stay below that rate (at their usual 15 or 16
    // bits, an eighth of it or less).
    INFO(large_declined << " of " << large << " angles >= 1/16 declined");
    CHECK(large >= 4000);
    CHECK(large_declined * 4096 <= 17 * large);
    CHECK(decided + declined == taken);
    // The edges: beyond max_d and far_d the longer format takes them (and d = 8 for float128, whose
    // reduction would not fit two limbs there); so do zero and, for float128, subnormals.
    const S one(1);
    lb::Big<L + 1> th{};
    CHECK(lb::atan2_fixed<S, F>(one, ldexp(one, F::max_d), th));
    CHECK(lb::atan2_fixed<S, F>(one, ldexp(one, 8), th) == (F::max_d >= 8));
    CHECK(lb::atan2_fixed<S, F>(ldexp(one, 9), one, th));
    CHECK(lb::atan2_fixed<S, F>(ldexp(one, F::far_d), one, th));
    CHECK(!lb::atan2_fixed<S, F>(ldexp(one, F::far_d + 1), one, th));
    CHECK(!lb::atan2_fixed<S, F>(S(0), one, th));
    if constexpr (std::is_same_v<S, float128>) CHECK(!lb::atan2_fixed<S, F>(std::numeric_limits<S>::denorm_min(), one, th));
}

TEST_CASE("mp50 atan2: outside the fast path atan2_q1 takes the wide route", "[unit]")
{
    lb::Big<5> th{};
    lb::Big<4> th128{};
    const float128 one128(1);
    CHECK(lb::atan2_fixed(one128, ldexp(one128, 40), th128));
    CHECK(!lb::atan2_fixed(one128, ldexp(one128, 41), th128));
    CHECK(!lb::atan2_fixed(std::numeric_limits<float128>::denorm_min(), one128, th128));  // subnormal
    const mp50 one(1), tiny = ldexp(mp50(1), -41);
    CHECK(lb::atan2_fixed(one, ldexp(one, 40), th));
    CHECK(!lb::atan2_fixed(one, ldexp(one, 41), th));   // exponents 41 apart
    CHECK(!lb::atan2_fixed(ldexp(one, 41), one, th));   // the same, swapped
    CHECK(!lb::atan2_fixed(mp50(0), one, th));
    CHECK(!lb::atan2_fixed(one, mp50(0), th));
    CHECK(!lb::atan2_fixed(-one, one, th));
    CHECK(atan2_q1(tiny, mp50(1)) == shockchain::detail::atan2_q1_wide(tiny, mp50(1)));
    // The wide route meets the same bound as atan2_q1 on the arguments of the fast path too.
    std::mt19937_64 g(41);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    const Ref u = to_ref(eps<mp50>()) / 2;
    Ref worst = 0;
    for (int i = 0; i < 500; ++i) {
        const mp50 y = ldexp(mp50(U(g)), -(i % 50)), x = mp50(U(g));
        const Ref r = atan2(to_ref(y), to_ref(x));
        using std::abs;
        const Ref e = abs(to_ref(shockchain::detail::atan2_q1_wide(y, x)) - r) / (r * u);
        if (e > worst) worst = e;
    }
    INFO("wide route worst " << static_cast<double>(worst) << " u");
    CHECK(worst <= 1 + std::ldexp(1.0, -25));
}
