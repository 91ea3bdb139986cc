/// \file
/// src/shockchain/contact/unloading_mesarovic_johnson_eq11_16.hpp: eqs. (11)-(16), the brackets of
/// eq. (15) and of its integral, and the recovered indentation.
///
/// Error-bound convention: see tests/test_material.cpp (u = eps/2 per correctly rounded operation;
/// pow is allowed 1 ulp = 2 u, the library atan2 bounds::atan2_u (2 u; 3 u for float128's libquadmath,
/// measured; tested below), Boost's incomplete beta 10 ulp = 20 u, which is Boost.Math's documented order for ibeta
/// with small parameters).
///
/// On the branch the exact input is s = (h0 - h)/delta; x = a/a0 is rounded from it by x_of_s(): relative
/// error xi <= 2.5 u (1 - s and 1 + s: u each, their product: u, halved by the sqrt; the sqrt: u). The tests
/// feed the functions that very pair (x_of_s(s), s) and compare with the reference at the exact
/// X = sqrt(1 - s^2).
#include "shockchain/contact/adhesion_mesarovic_johnson_eq15.hpp"
#include "shockchain/contact/plastic_storakers_eq05_10.hpp"
#include "shockchain/contact/unloading_mesarovic_johnson_eq11_16.hpp"
#include "shockchain/material.hpp"

#include "support/bounds.hpp"
#include "support/reference.hpp"
#include "support/within_eps.hpp"

#include <boost/math/quadrature/tanh_sinh.hpp>
#include <boost/math/special_functions/gamma.hpp>

#include <algorithm>
#include <random>

using namespace shockchain;
using namespace shockchain::test;
using shockchain::Scalars;

namespace {
/// s = (h0 - h)/delta across the branch: from the start of unloading (s -> 0, x -> 1) to opening
/// (s -> 1, x -> 0), both sides of the series switches of g (x^2 = 1/16, s = 0.968) and I (x^2 = 1/2).
const char* const s_grid[] = {"0",   "1e-30", "1e-17", "1e-9", "1e-5", "0.01", "0.1",  "0.3",    "0.5",     "0.7",
                              "0.7071", "0.7072", "0.75", "0.9", "0.95", "0.968", "0.9683", "0.97", "0.99", "0.999",
                              "0.99999", "0.9999999"};

template <class S> struct Branch {
    S E = e_star_like(lit<S>("70e9"), lit<S>("0.30"));
    S R0 = lit<S>("25e-6");
    S c2 = lit<S>("1.43");
    S sy = lit<S>("146e6");
    S p0 = S(3) * sy;
    S w = lit<S>("0.5");
    S h0 = lit<S>("1e-6");
    S a0 = storakers::contact_radius(c2, R0, h0);
    S delta = unloading::recoverable_indentation(p0, a0, E);
    S A = adhesion::coefficient(w, E);
};

/// B(x^2; 7/4, 1/2) = 2 int_0^x t^(5/2) / sqrt(1 - t^2) dt = 2 int_0^asin(x) sin(phi)^(5/2) dphi (t = sin phi:
/// no endpoint singularity left but the mild phi^(5/2) at 0), by tanh-sinh in Ref to 1e-70: independent
/// of Boost's ibeta and of the code's complement identity.
Ref incomplete_beta_7_4_1_2(const Ref& x)
{
    static boost::math::quadrature::tanh_sinh<Ref> ts(12);
    const Ref th = asin(x);
    return 2 * ts.integrate([](const Ref& phi) { const Ref sn = sin(phi); return sn * sn * sqrt(sn); }, Ref(0), th,
                            Ref("1e-70"));
}
} // namespace

TEMPLATE_LIST_TEST_CASE("eq (15) equals F0 times eq (16)", "[property]", Scalars)
{
    using S = TestType;
    const Branch<S> b;
    const S F0 = pi<S>() * b.p0 * b.a0 * b.a0;  // as f0() of regime.hpp
    for (const bool adh : {false, true}) {
        const S A = adh ? b.A : S(0);
        const S chi = adh ? unloading::chi(b.w, b.E, b.p0, b.a0) : S(0);
        for (const char* s_text : s_grid) {
            const S s = lit<S>(s_text), x = unloading::x_of_s(s);
            const S rep = unloading::force_repulsive(b.p0, b.a0, x, s);
            const S ad = adhesion::force(A, b.a0 * x);
            INFO("adhesion " << adh << ", s = " << s_text << ", x = " << to_double(x));
            // Both share g(x, s). Repulsive: eq. (15) 2p0 a0 a0 g, three products (3 u); eq. (16) 2/pi g
            // (pi, the quotient, the product: 3 u), F0 (pi and three products: 4 u), the product by F0 (u):
            // 11 u together. Adhesive: eq. (15) A = 2 sqrt(2 pi w E*) (2.5 u), a = a0 x (u, 1.5 u through
            // a^(3/2)), -A a sqrt(a) (3 u): 7 u; eq. (16) chi of eq. (11) (8.75 u, see the chi test, halved by
            // the square root: 4.4 u), 1 - 2/pi (4.5 u), /pi (2 u), square root of these (3.75 u + u), times
            // x sqrt(x) (2.5 u), then F0 and the product (5 u): 16.7 u; 23.7 u together. The two sums (2 u).
            // Bound on the scale |rep| + |ad|: 11 + 23.7 + 2 = 36.7 u = 18.4 eps -> 19.
            const S scale = abs(rep) + abs(ad);
            CHECK_THAT(unloading::force(b.p0, b.a0, A, x, s),
                       within_eps(F0 * unloading::force_ratio(chi, x, s), 19, scale));
        }
    }
}

TEMPLATE_LIST_TEST_CASE("the library atan2 is within bounds::atan2_u of atan2 at 100 digits", "[unit]", Scalars)
{
    // The premise of bounds::g_u and bounds::I_u: theta() (the atan2 of S that it uses) within atan2_u<S>() u
    // of atan2 of the same inputs at 100 digits. Sample (fixed seed): 4000 branch pairs (x_of_s(s), s) and
    // 2000 arbitrary pairs in [0, 1]^2, each coordinate from two uniform doubles (more bits than one), plus
    // the worst points of the measurement behind bounds::atan2_u: libquadmath's atan2q (float128; 2.36 and
    // 2.38 u, above the 2 u of 1 ulp) and Boost's generic atan2 at mp50's own precision (10.5 and 9.1 u,
    // which theta() avoids by a wider type).
    using S = TestType;
    const double k = bounds::atan2_u<S>();
    const Ref u = to_ref(eps<S>()) / 2;
    std::mt19937_64 gen(20261214);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    const auto draw = [&] {
        const S r = S(U(gen)) + S(U(gen)) * lit<S>("1e-16");
        return r > S(1) ? S(1) : r;
    };
    double worst = 0;
    S wx = S(0), ws = S(0);
    const auto measure = [&](const S& x, const S& s) {
        const Ref ex = atan2(to_ref(x), to_ref(s));
        if (ex == 0) return;
        const double e = to_double(abs((to_ref(unloading::theta(x, s)) - ex) / ex) / u);
        if (e > worst) {
            worst = e;
            wx = x;
            ws = s;
        }
    };
    for (int i = 0; i < 4000; ++i) {
        const S s = draw();
        measure(unloading::x_of_s(s), s);
    }
    for (int i = 0; i < 2000; ++i) {
        const S x = draw();
        measure(x, draw());
    }
    measure(lit<S>("0.584592479284020694052514954819343984"), lit<S>("0.971442061582619262428949900314321116"));
    measure(lit<S>("0.5142836718649274909453343535260109646828"), lit<S>("0.8576201401862759355399641663838388231323"));
    measure(lit<S>("0.1979413018836214546216598477266286388694"), lit<S>("0.7144613071531737876139512525169211548572"));
    measure(lit<S>("0.3197557927810016080010133989489820326314"), lit<S>("0.947499991020049118370049340077158754717"));
    INFO("worst " << worst << " u at x = " << str(wx) << ", s = " << str(ws) << "; allowance " << k << " u");
    CHECK(worst <= k);
    // pi/2 at (1, 0) is the correctly rounded pi/2 (bounds of the s = 0 end use u there)
    CHECK(unloading::theta(S(1), S(0)) == pi<S>() / S(2));
}

TEMPLATE_LIST_TEST_CASE("g bracket of eq (15) equals arcsin x - x sqrt(1 - x^2) at 100 digits", "[unit]", Scalars)
{
    using S = TestType;
    for (const char* s_text : s_grid) {
        const S s = lit<S>(s_text), x = unloading::x_of_s(s);
        const Ref sr = to_ref(s), X = sqrt(1 - sr * sr), g = asin(X) - X * sr;
        // bounds::g_u: series in x (x^2 < 1/16): x's error xi (2.5 u) times the condition x g'/g = 2x^3/(s g)
        // (3 for small x); term n carries (4n + 4) u (its recurrences), weighted by x^(2n) <= 16^-n: 4.3 u;
        // recursive summation of N terms: N u; truncation: eps/15 = 0.13 u. Closed form atan2(x, s) - x s:
        // dg/dx = s - s = 0 at x^2 + s^2 = 1, so xi cancels at first order; atan2 (atan2_u of theta), x s (u of
        // x s), the difference (u of g), relative to g: the cancellation of the closed form, 47 at x = 1/4,
        // 1.5 at x = 1.
        const double k_u = bounds::g_u(x, sr);
        INFO("s = " << s_text << ", x = " << to_double(x) << ", bound " << k_u / 2 << " eps");
        CHECK_THAT(unloading::g_bracket(x, s), within_eps_of<S>(g, std::ceil(k_u / 2)));
    }
    CHECK(unloading::g_bracket(S(0), S(1)) == S(0));
}

TEMPLATE_LIST_TEST_CASE("energy bracket equals x - sqrt(1 - x^2) arcsin x - x^3/3 at 100 digits", "[unit]", Scalars)
{
    using S = TestType;
    for (const char* s_text : s_grid) {
        const S s = lit<S>(s_text), x = unloading::x_of_s(s);
        if (x == S(0)) continue;
        const Ref sr = to_ref(s), X = sqrt(1 - sr * sr), I = X - sr * asin(X) - X * X * X / 3;
        // bounds::I_u: series in x (x^2 < 1/2): xi (2.5 u) times the condition x I'/I = x^2 g/(s I) (5 for
        // small x, 6 at x^2 = 1/2); term n carries (4n + 7) u, weighted by x^(2n) <= 2^-n: 11 u; summation
        // N u; truncation: the tail after |term| <= eps sum is at most term x^2/(1 - x^2) <= eps sum = 2 u.
        // Closed form x - s atan2(x, s) - x^3/3: dI/dx = 1 - s^2 - x^2 = 0, so xi cancels at first order;
        // atan2 (atan2_u of s theta), s theta (u), x^3/3 (3 u of x^3/3), two differences (u of |x - s theta|
        // and of I).
        const double k_u = bounds::I_u(x, sr);
        INFO("s = " << s_text << ", x = " << to_double(x) << ", bound " << k_u / 2 << " eps");
        CHECK_THAT(unloading::energy_bracket(x, s), within_eps_of<S>(I, std::ceil(k_u / 2)));
    }
}

TEMPLATE_LIST_TEST_CASE("chi of eq (11) equals its closed form at 100 digits", "[unit]", Scalars)
{
    using S = TestType;
    const Branch<S> b;
    // pi/(2 pi - 4): the rounded pi enters with condition |1 - 2pi/(2pi - 4)| = 1.75 (1.75 u), the
    // difference (u), the quotient (u); times w, E* (2 u); p0^2 a0 (2 u) and the quotient (u): 8.75 u -> 5 eps.
    CHECK_THAT(unloading::chi(b.w, b.E, b.p0, b.a0),
               within_eps_of<S>(ref::chi(to_ref(b.w), to_ref(b.E), to_ref(b.p0), to_ref(b.a0)), 5));
}

TEMPLATE_LIST_TEST_CASE("unloading force equals F0 = pi p0 a0^2 at a = a0 and vanishes at a = 0", "[unit]", Scalars)
{
    using S = TestType;
    const Branch<S> b;
    // 2 p0 a0 a0 g(1, 0): g = atan2(1, 0) - 0 = pi/2 (2 u), three products (3 u): 5 u; pi p0 a0 a0: 4 u.
    // 9 u = 4.5 eps -> 5.
    CHECK_THAT(unloading::force_repulsive(b.p0, b.a0, S(1), S(0)), within_eps(pi<S>() * b.p0 * b.a0 * b.a0, 5));
    CHECK(unloading::force(b.p0, b.a0, b.A, S(0), S(1)) == S(0));
    CHECK(unloading::force_repulsive(b.p0, b.a0, S(0), S(1)) == S(0));
}

TEMPLATE_LIST_TEST_CASE("eq (15) equals its closed form at 100 digits", "[unit]", Scalars)
{
    using S = TestType;
    const Branch<S> b;
    for (const char* s_text : s_grid) {
        const S s = lit<S>(s_text), x = unloading::x_of_s(s);
        const Ref sr = to_ref(s), X = sqrt(1 - sr * sr);
        const Ref rep = 2 * to_ref(b.p0) * to_ref(b.a0) * to_ref(b.a0) * (asin(X) - X * sr);
        const Ref ad = ref::adhesive_force(to_ref(b.w), to_ref(b.E), to_ref(b.a0) * X);
        // Repulsive: g as in the bracket test (bound e_g) plus three products (3 u). Adhesive: A (2.5 u),
        // a = a0 x (xi + u = 3.5 u, times 3/2 through a^(3/2)), -A a sqrt(a) (3 u): 10.75 u. The sum (u).
        const double e_g = bounds::g_u(x, sr);
        const Ref scale = abs(rep) + abs(ad);
        const double k_u = to_double(((e_g + 3) * abs(rep) + Ref(10.75) * abs(ad) + abs(rep + ad)) / scale);
        INFO("s = " << s_text << ", bound " << k_u / 2 << " eps of |rep| + |ad|");
        CHECK_THAT(unloading::force(b.p0, b.a0, b.A, x, s), within_eps_of<S>(rep + ad, std::ceil(k_u / 2), scale));
    }
}

TEMPLATE_LIST_TEST_CASE("g bracket takes its closed form for x^2 >= 1/16 and its series below, on the grid both", "[unit]", Scalars)
{
    // The switch of g_bracket() (closed_form()): the grid of these tests reaches both sides of it
    // (x^2 = 1/16 at s = sqrt(15)/4 = 0.968), so the bounds above are checked on both evaluations.
    using S = TestType;
    int closed = 0, series = 0;
    for (const char* s_text : s_grid) {
        const S s = lit<S>(s_text), x = unloading::x_of_s(s);
        ++(unloading::closed_form(x) ? closed : series);
    }
    CHECK(closed > 0);
    CHECK(series > 0);
    CHECK(unloading::closed_form(S(1) / S(4)));
    CHECK(!unloading::closed_form(S(1) / S(4) - eps<S>()));
}

TEMPLATE_LIST_TEST_CASE("recovered indentation of eq (14) equals its closed form at 100 digits", "[unit]", Scalars)
{
    using S = TestType;
    const Branch<S> b;
    const Ref delta = ref::recoverable_indentation(to_ref(b.p0), to_ref(b.a0), to_ref(b.E));
    // delta = 2 p0 a0 / E*: the product and the quotient, 2 u = 1 eps.
    CHECK_THAT(unloading::recoverable_indentation(b.p0, b.a0, b.E), within_eps_of<S>(delta, 1));
    CHECK_THAT(unloading::opening_overlap(b.h0, b.p0, b.a0, b.E),
               within_eps_of<S>(to_ref(b.h0) - delta, 1, to_ref(b.h0)));  // 2 u of delta <= h0, one difference
    for (const char* x_text : {"0", "0.3", "0.7", "0.99"}) {
        const S a = b.a0 * lit<S>(x_text);
        const Ref X = to_ref(a) / to_ref(b.a0), hu = delta * sqrt(1 - X * X);
        // x = a/a0 (u) moves 1 - x^2 with condition 2x^2/s^2, halved by the sqrt: (x^2/s^2) u; 1 - x, 1 + x,
        // their product (3 u, halved: 1.5 u), the sqrt (u), delta (2 u), the product (u): (5.5 + x^2/s^2) u.
        const double k_u = 5.5 + to_double(X * X / (1 - X * X));
        INFO("a/a0 = " << x_text);
        CHECK_THAT(unloading::recovered_indentation(b.p0, b.a0, b.E, a), within_eps_of<S>(hu, std::ceil(k_u / 2)));
    }
    CHECK(unloading::recovered_indentation(b.p0, b.a0, b.E, b.a0) == S(0));
}

TEMPLATE_LIST_TEST_CASE("unloading contact radius inverts eqs (13)-(14)", "[unit]", Scalars)
{
    using S = TestType;
    const Branch<S> b;
    const Ref delta = ref::recoverable_indentation(to_ref(b.p0), to_ref(b.a0), to_ref(b.E));
    // The ends are exact: a = a0 at h = h0 (s = 0, x = 1) and a = 0 at and beyond opening (s clamped to 1).
    CHECK(unloading::contact_radius(b.h0, b.a0, b.p0, b.E, b.h0) == b.a0);
    CHECK(unloading::contact_radius(b.h0, b.a0, b.p0, b.E, b.h0 - S(2) * b.delta) == S(0));
    for (const char* s_text : {"1e-9", "0.1", "0.5", "0.9"}) {
        const S h = b.h0 - lit<S>(s_text) * b.delta;
        const Ref sr = (to_ref(b.h0) - to_ref(h)) / delta, X = sqrt(1 - sr * sr);
        // s = (h0 - h)/delta: delta (2 u), the difference (u), the quotient (u): 4 u, moving x with
        // condition s^2/x^2; 1 - s, 1 + s, product (3 u, halved), sqrt (u), times a0 (u): (3.5 + 4 s^2/x^2) u.
        const double k_u = 3.5 + 4 * to_double(sr * sr / (X * X));
        INFO("s = " << s_text);
        CHECK_THAT(unloading::contact_radius(b.h0, b.a0, b.p0, b.E, h), within_eps_of<S>(to_ref(b.a0) * X, std::ceil(k_u / 2)));
    }
}

TEMPLATE_LIST_TEST_CASE("unloading energies equal their closed forms at 100 digits", "[unit]", Scalars)
{
    using S = TestType;
    const Branch<S> b;
    // Full repulsive energy 8 p0^2 a0^3 / (3 E*) = 2 p0 a0^2 delta I(1) with I(1) = 2/3: I(1, 0) = 1 - 0 - 1/3
    // (1/3 and the difference: 2 u), four products (4 u): 6 u = 3 eps, taking delta as given.
    const Ref full = 2 * to_ref(b.p0) * to_ref(b.a0) * to_ref(b.a0) * to_ref(b.delta) * Ref(2) / 3;
    CHECK_THAT(unloading::energy_repulsive(b.p0, b.a0, b.delta, S(1), S(0)), within_eps_of<S>(full, 3));
    // Adhesive energy -1/2 A a0^(3/2) delta B(x^2; 7/4, 1/2), B by quadrature here (incomplete_beta_7_4_1_2),
    // B(1) = G(7/4) G(1/2) / G(9/4).
    const Ref pre = -to_ref(b.A) * pow(to_ref(b.a0), Ref(3) / 2) * to_ref(b.delta) / 2;
    const Ref B1 = bounds::beta_complete_7_4_1_2();
    // The quadrature reference itself reproduces the complete beta.
    CHECK(abs(incomplete_beta_7_4_1_2(Ref(1)) - B1) < Ref("1e-65") * B1);
    // Prefactor: A a0 sqrt(a0) delta / 2: sqrt(a0) (u), three products (3 u), the halving exact: 4 u.
    // B at x = 1: Boost's complete beta (20 u): 24 u = 12 eps.
    // B below: Boost's ibeta (20 u), plus the rounding of z = x^2 (2 xi + u = 6 u) times the condition
    // z B'(z)/B = x^(7/2)/(s B) for the direct form (x^2 <= 3/4); for x^2 > 3/4 the code forms
    // B(1) - B(s^2; 1/2, 7/4) from s: two ibeta (20 u of each term), s^2 (u, condition 1/2 in the second
    // term) and the difference (u of B), the whole relative to B (the cancellation B(1)/B <= 2.6).
    CHECK_THAT(unloading::energy_adhesive(b.A, b.a0, b.delta, S(1), S(0)), within_eps_of<S>(pre * B1, 12));
    for (const char* s_text : {"0.999", "0.9", "0.6", "0.5", "0.4", "0.1", "1e-3", "1e-9", "1e-20"}) {
        const S s = lit<S>(s_text), x = unloading::x_of_s(s);
        const Ref sr = to_ref(s), X = sqrt(1 - sr * sr);
        const Ref B = incomplete_beta_7_4_1_2(X);
        const double k_u = 4 + bounds::B_u(s, sr, B);
        INFO("s = " << s_text << ", bound " << k_u / 2 << " eps");
        CHECK_THAT(unloading::energy_adhesive(b.A, b.a0, b.delta, x, s), within_eps_of<S>(pre * B, std::ceil(k_u / 2)));
    }
    CHECK(unloading::energy_adhesive(b.A, b.a0, b.delta, S(0), S(1)) == S(0));
    CHECK(unloading::energy_adhesive(S(0), b.a0, b.delta, S(1), S(0)) == S(0));
}
