/// \file
/// The general-law chain kernel, detail::general_law_block() behind detail::particle_contact_forces()
/// (src/shockchain/chain.hpp), against update() (src/shockchain/contact/regime.hpp): for every contact j of
/// [lo, hi) the force, the stiffness (with Monitor) and every field of the history are those of update() on
/// a copy of the same starting history, and contacts outside [lo, hi) are untouched. The kernel evaluates
/// the operations of update() for a block of contacts at once (general_law_lanes(): both the plastic and
/// the eq. (15) branch for every contact, selecting the result of its own branch and its labels; then the
/// virgin elastic contacts and those whose bracket takes its series, one at a time), never a different
/// operation: the same operations on the same values, so the claim is exact equality of the bit patterns,
/// with no tolerance. A skipped correction, a wrong select or one reordered product would show here.
///
/// update() shares those pieces with the kernel, so it is held bitwise to branchwise_update() below, the
/// law as it was written before the rearrangement (one branch per regime, with the scalar functions of
/// eqs. (3), (8), (15)). A few single contacts are checked against their closed forms and the label rule.
///
/// States come from a fixed-seed generator that covers every path: virgin at h < 0, h = 0, 0 < h < h_y,
/// h = h_y, h > h_y; yielded at h > h0 and h = h0; eq. (15) in closed form and in its series (h up to 1000 ulp
/// above h_open as well); open at s = 1 exactly, at h = h_open exactly and below; every previous label with h
/// above, at and below h_prev. The test counts the paths each contact takes and requires every count > 0,
/// so it fails if the generator stops reaching one.

#include "shockchain/chain.hpp"

#include <catch2/catch.hpp>

#include <boost/math/special_functions/next.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <iomanip>
#include <limits>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

using namespace shockchain;

namespace {

// ---------------------------------------------------------------------------------------------------
// Exact comparison.

/// The IEEE value of \p x (the raw binary128 of a float128).
template <class S> auto raw(const S& x)
{
    if constexpr (std::is_same_v<S, float128>) return x.backend().value();
    else return x;
}

/// Same bit pattern, and a number: == alone would let -0 pass for +0, and the bit pattern alone a NaN.
template <class S> bool identical(const S& a, const S& b)
{
    const auto ra = raw(a), rb = raw(b);
    static_assert(sizeof ra == sizeof rb);
    return !__builtin_isnan(ra) && !__builtin_isnan(rb) && ra == rb && std::memcmp(&ra, &rb, sizeof ra) == 0;
}

template <class S> std::string text(const S& x)
{
    std::ostringstream os;
    os << std::setprecision(std::numeric_limits<S>::max_digits10) << x;
    return os.str();
}

/// The differences found, with the first one described.
class Diff {
public:
    template <class S> void num(const char* what, std::size_t j, const S& got, const S& want)
    {
        if (!identical(got, want)) note(what, j, text(got), text(want));
    }
    void val(const char* what, std::size_t j, int got, int want)
    {
        if (got != want) note(what, j, std::to_string(got), std::to_string(want));
    }
    template <class S> void hist(std::size_t j, const ContactHistory<S>& got, const ContactHistory<S>& want)
    {
        val("regime", j, int(got.regime), int(want.regime));
        val("yielded", j, got.yielded, want.yielded);
        val("opened", j, got.opened, want.opened);
        num("h0", j, got.h0, want.h0);
        num("a0", j, got.a0, want.a0);
        num("h_prev", j, got.h_prev, want.h_prev);
    }
    /// Empty when all agree.
    std::string report() const
    {
        return count_ == 0 ? std::string() : std::to_string(count_) + " differences; first: " + first_;
    }

private:
    void note(const char* what, std::size_t j, const std::string& got, const std::string& want)
    {
        if (count_++ == 0) first_ = "contact " + std::to_string(j) + ", " + what + ": " + got + " instead of " + want;
    }
    long count_ = 0;
    std::string first_;
};

// ---------------------------------------------------------------------------------------------------
// The reference law.

/// update() as first written, kept here as the fixed reference of the kernel and of update() itself:
/// one branch per regime, eq. (15) through unloading::force() with and without adhesion. (update() was
/// once split into deferred parts for an earlier kernel, and is one function again; this copy held it
/// bitwise through both changes.)
template <bool WithStiffness, class S>
S branchwise_update(const ContactLaw<S>& law, ContactHistory<S>& c, const S& h, S* k_rep)
{
    S F;
    const bool loaded = positive(h);
    if (law.p.model == ContactModel::hertz) {
        c.regime = loaded ? Regime::elastic : Regime::separated;
        F = loaded ? detail::elastic_force(law, h) : S(0);
        if constexpr (WithStiffness) *k_rep = loaded ? hertz::stiffness(law.p.E_star, law.p.R0, h) : S(0);
    } else if (law.p.model == ContactModel::plastic_linear) {
        c.regime = loaded ? Regime::plastic : Regime::separated;
        F = loaded ? detail::plastic_force(law, h, storakers::contact_radius(law.p.c2, law.p.R0, h)) : S(0);
        if constexpr (WithStiffness) *k_rep = loaded ? law.k : S(0);
    } else if (!c.yielded && (le(h, S(0)) || lt(h, law.h_y))) {
        c.regime = loaded ? Regime::elastic : Regime::separated;
        F = loaded ? detail::elastic_force(law, h) : S(0);
        if constexpr (WithStiffness) *k_rep = loaded ? hertz::stiffness(law.p.E_star, law.p.R0, h) : S(0);
    } else if (!c.yielded || ge(h, c.h0)) {
        c.yielded = true;
        c.h0 = h;
        c.a0 = sqrt_rn(law.two_c2_R0 * h);
        c.regime = Regime::plastic;
        F = detail::plastic_force(law, h, c.a0);
        if constexpr (WithStiffness) *k_rep = unloading::stiffness_repulsive(law.p.E_star, c.a0);
    } else {
        const S delta = law.delta_per_a0 * c.a0;
        const S s = (c.h0 - h) / delta;
        if (ge(s, S(1))) {
            c.regime = Regime::open;
            c.opened = true;
            F = S(0);
            if constexpr (WithStiffness) *k_rep = S(0);
        } else {
            const S x = unloading::x_of_s(s);
            F = unloading::force(law.p.p0, c.a0, law.A, x, s);
            if constexpr (WithStiffness) *k_rep = unloading::stiffness_repulsive(law.p.E_star, c.a0 * x);
            if (lt(h, c.h_prev)) c.regime = Regime::unloading;
            else if (gt(h, c.h_prev) || c.regime == Regime::open) c.regime = Regime::reloading;
            else if (c.regime == Regime::plastic) c.regime = Regime::unloading;
        }
    }
    c.h_prev = h;
    return F;
}

// ---------------------------------------------------------------------------------------------------
// Laws and chains.

/// Aluminium-like particle contacts, SI units.
template <class S>
ContactLaw<S> aluminium(ContactModel model, bool adhesion, YieldRule rule = YieldRule::repulsive_force,
                        AdhesionRadius radius = AdhesionRadius::branch)
{
    ContactParams<S> p{};
    p.E_star = S(38e9);
    p.R0 = S(25e-6);
    p.sigma_y = S(100e6);
    p.c2 = S(1.43);
    p.p0 = S(3) * p.sigma_y;
    p.w = S(0.5);
    p.adhesion = adhesion;
    p.model = model;
    p.yield_rule = rule;
    p.adhesion_radius = radius;
    return ContactLaw<S>(p);
}

template <class S> struct NamedLaw {
    std::string name;
    ContactLaw<S> law;
};

/// Every general-law variant: the elastoplastic law with both yield rules and both adhesion radii, with
/// and without adhesion; Hertz with adhesion (without it the Hertz fast path applies); the linear law.
template <class S> std::vector<NamedLaw<S>> general_laws()
{
    std::vector<NamedLaw<S>> v;
    for (const bool adh : {false, true})
        for (const YieldRule rule : {YieldRule::repulsive_force, YieldRule::net_force})
            for (const AdhesionRadius radius : {AdhesionRadius::branch, AdhesionRadius::plastic})
                v.push_back({std::string("elastoplastic, adhesion ") + (adh ? "on" : "off") + ", " +
                                 (rule == YieldRule::net_force ? "net_force" : "repulsive_force") + ", " +
                                 (radius == AdhesionRadius::plastic ? "plastic" : "branch") + " radius",
                             aluminium<S>(ContactModel::elastoplastic, adh, rule, radius)});
    v.push_back({"hertz, adhesion on", aluminium<S>(ContactModel::hertz, true)});
    v.push_back({"plastic_linear, adhesion off", aluminium<S>(ContactModel::plastic_linear, false)});
    v.push_back({"plastic_linear, adhesion on", aluminium<S>(ContactModel::plastic_linear, true)});
    return v;
}

template <class S> ChainModel<S> chain_of(const ContactLaw<S>& law, int n)
{
    ChainModel<S> md{};
    md.n = n;
    md.pp = law;
    return md;
}

/// Sentinels in f and k_rep, which the kernel must not write outside [lo, hi) (nor k_rep without Monitor).
template <class S> S untouched_f() { return S(-1) / S(3); }
template <class S> S untouched_k() { return S(-2) / S(7); }

// ---------------------------------------------------------------------------------------------------
// The state generator.

/// Uniform in [a, b) from the raw 64-bit output: the same numbers with every standard library.
double uniform(std::mt19937_64& g, double a, double b)
{
    return a + (b - a) * (static_cast<double>(g() >> 11) * 0x1p-53);
}

template <class T> T pick(std::mt19937_64& g, std::initializer_list<T> xs)
{
    return xs.begin()[g() % xs.size()];
}

template <class S> S larger(const S& a, const S& b) { return a < b ? b : a; }

/// (h0, h) with h0 >= \p h0_from and s = (h0 - h) / delta == 1 exactly in the kernel's operations
/// (delta = delta_per_a0 a0, a0 of eq. (9)): the first found by stepping h0 and h ulp by ulp.
template <class S> std::pair<S, S> at_s_one(const ContactLaw<S>& law, S h0)
{
    for (int t = 0; t < 100000; ++t, h0 = boost::math::float_next(h0)) {
        const S d = law.delta_per_a0 * sqrt_rn(law.two_c2_R0 * h0);
        S h = boost::math::float_advance(h0 - d, -3);
        for (int i = 0; i < 7; ++i, h = boost::math::float_next(h))
            if ((h0 - h) / d == S(1)) return {h0, h};
    }
    FAIL("no overlap with s = 1 found");
    return {};
}

/// What a generated contact is meant to reach. The exact ones need an overlap equal to a computed value:
/// they are placed after a particle at u = 0 (then h = 0 - (-h) exactly).
enum class Kind {
    virgin_negative,
    virgin_zero,
    virgin_elastic,
    virgin_yield,
    virgin_at_h_y,    // exact
    plastic_above,
    plastic_at_h0,
    closed,
    series,
    open_below,
    open_at_s1,       // exact
    at_h_open,        // exact
    above_h_open,     // exact
    below_h_open,     // exact
    count
};

bool exact(Kind k)
{
    return k == Kind::virgin_at_h_y || k == Kind::open_at_s1 || k == Kind::at_h_open || k == Kind::above_h_open ||
           k == Kind::below_h_open;
}

template <class S> class Generator {
public:
    Generator(const ContactLaw<S>& law, std::uint64_t seed)
        : law_(law), g_(seed),
          H_(storakers::yield_overlap(law.p.E_star, law.p.c2, law.p.sigma_y, law.p.R0)),
          floor_(law.h_y > S(0) ? law.h_y : H_ / S(100))
    {
    }

    /// A chain of \p n particles: displacements, histories of contacts 1..n-1, untouched_f/k elsewhere.
    /// Contacts 1..virgin_prefix-1 are virgin at h < 0, h = 0 and 0 < h < h_y in turn (the kernel's
    /// all-virgin blocks), the others of every kind.
    ChainState<S> state(int n, std::size_t virgin_prefix = 0)
    {
        const std::size_t N = static_cast<std::size_t>(n);
        ChainState<S> st;
        st.u.assign(N, S(0));
        st.hist.assign(N + 1, ContactHistory<S>{});
        st.f.assign(N + 1, untouched_f<S>());
        st.k_rep.assign(N + 1, untouched_k<S>());
        // Every kind in turn, eq. (15) in closed form (most contacts of a compacted chain) three times and
        // its series twice, shuffled (Fisher-Yates on the raw output: the same order everywhere).
        std::vector<Kind> cycle = {Kind::closed, Kind::closed, Kind::series};
        for (int k = 0; k < static_cast<int>(Kind::count); ++k) cycle.push_back(static_cast<Kind>(k));
        std::vector<Kind> kinds;
        for (std::size_t i = 0; i < N; ++i) kinds.push_back(cycle[i % cycle.size()]);
        for (std::size_t i = kinds.size() - 1; i > 0; --i) std::swap(kinds[i], kinds[g_() % (i + 1)]);
        std::size_t next = 0;
        for (std::size_t j = 1; j < N; ++j) {
            const S up = st.u[j - 1];
            if (j < virgin_prefix) {
                constexpr Kind virgin_kinds[] = {Kind::virgin_negative, Kind::virgin_zero, Kind::virgin_elastic};
                st.hist.set(j, make(virgin_kinds[j % 3], up, st.u[j]));
                continue;
            }
            const Kind k = kinds[next];
            if (exact(k) && up != S(0)) {  // a contact at h = u[j-1] that brings u back to 0
                st.u[j] = S(0);
                st.hist.set(j, reset(up));
                continue;
            }
            ++next;
            st.hist.set(j, make(k, up, st.u[j]));
        }
        return st;
    }

private:
    S U(double a, double b) { return S(uniform(g_, a, b)); }
    bool coin(double p) { return uniform(g_, 0, 1) < p; }
    S a0_of(const S& h0) const { return sqrt_rn(law_.two_c2_R0 * h0); }
    S delta_of(const S& h0) const { return law_.delta_per_a0 * a0_of(h0); }
    S h_open_of(const S& h0) const { return unloading::opening_overlap(h0, law_.p.p0, a0_of(h0), law_.p.E_star); }

    /// h0 with (h0 - h) / delta(h0) close to s (a fixed point: delta grows like sqrt(h0)), at least floor_.
    S h0_for(const S& h, const S& s) const
    {
        S h0 = larger(h, H_);
        for (int i = 0; i < 60; ++i) h0 = larger(floor_, h + s * delta_of(h0));
        return h0;
    }

    ContactHistory<S> virgin()
    {
        ContactHistory<S> c;
        c.h_prev = U(-1, 1) * larger(law_.h_y, H_ / S(10));
        c.regime = c.h_prev > S(0) ? Regime::elastic : Regime::separated;
        return c;
    }

    /// A yielded history (a0 of eq. (9) at h0 >= h_y) with a previous label and h_prev above, at or below h;
    /// h_prev <= h0. Plastic and open labels are also given their reachable h_prev (h0; at or below h_open);
    /// the other combinations are not reachable from a virgin contact, but the claim is for any history and
    /// they reach the label selects that reachable ones leave out.
    ContactHistory<S> yielded(const S& h0, const S& h)
    {
        ContactHistory<S> c;
        c.yielded = true;
        c.h0 = h0;
        c.a0 = a0_of(h0);
        c.regime = pick(g_, {Regime::plastic, Regime::unloading, Regime::reloading, Regime::open});
        const S delta = delta_of(h0);
        if ((c.regime == Regime::plastic || c.regime == Regime::open) && coin(0.4)) {
            c.h_prev = c.regime == Regime::plastic ? h0 : h_open_of(h0) - U(0, 1) * delta;
        } else {
            const int dir = h < h0 ? pick(g_, {0, 1, 2}) : pick(g_, {0, 1});  // h rose, stayed, fell
            c.h_prev = dir == 0 ? h - U(0.001, 1) * delta : dir == 1 ? h : h + U(0.001, 1) * (h0 - h);
        }
        c.opened = c.regime == Regime::open || coin(0.3);
        return c;
    }

    /// History of a contact at the given overlap \p h (any sign) that resets u to 0.
    ContactHistory<S> reset(const S& h)
    {
        if (coin(0.3)) return virgin();
        if (h <= S(0)) return yielded(H_ * U(1, 20), h);
        return yielded(h0_for(h, U(0, 1.5)), h);
    }

    /// The contact of kind \p k after a particle at \p up: sets \p uj and returns the history.
    ContactHistory<S> make(Kind k, const S& up, S& uj)
    {
        using boost::math::float_advance;
        const auto set_h = [&](const S& h_target) {
            uj = up - h_target;
            return up - uj;  // the overlap the kernel will see
        };
        const auto set_exact = [&](const S& h) {
            uj = -h;
            REQUIRE(up - uj == h);
            return h;
        };
        switch (k) {
        case Kind::virgin_negative: set_h(-U(0.01, 5) * H_); return virgin();
        case Kind::virgin_zero: uj = up; return virgin();
        case Kind::virgin_elastic: set_h(U(0.001, 0.999) * (law_.h_y > S(0) ? law_.h_y : H_)); return virgin();
        case Kind::virgin_yield: set_h(larger(law_.h_y, H_) * U(1.0001, 20)); return virgin();
        case Kind::virgin_at_h_y: set_exact(law_.h_y); return virgin();
        case Kind::plastic_above: {
            const S h = set_h(H_ * U(1.5, 20));
            S h0 = coin(0.2) ? boost::math::float_prior(h) : floor_ + U(0, 1) * (h - floor_);
            if (!(h0 < h)) h0 = boost::math::float_prior(h);
            return yielded(h0, h);
        }
        case Kind::plastic_at_h0: {
            const S h = set_h(H_ * U(1, 20));
            return yielded(h, h);
        }
        case Kind::closed: {  // s in (0, 0.96): x^2 > 0.078; sometimes h0 a few ulp above h (s ~ 0, x ~ 1)
            const S h = set_h(H_ * U(1, 20));
            return yielded(coin(0.15) ? float_advance(h, 1 + int(g_() % 8)) : h0_for(h, U(0.001, 0.96)), h);
        }
        case Kind::series: {  // 1 - s from 10^-1.6 (x^2 ~ 0.05) down to 100 ulp of 1
            const S h = set_h(H_ * U(1, 20));
            const double e = uniform(g_, 1.6, std::numeric_limits<S>::digits10 - 2);
            return yielded(h0_for(h, S(1) - S(std::pow(10.0, -e))), h);
        }
        case Kind::open_below: {
            const S h0 = H_ * U(1, 20);
            const S h = set_h(h0 - U(1.0001, 4) * delta_of(h0));
            return yielded(h0, h);
        }
        case Kind::open_at_s1: {
            const auto [h0, h] = at_s_one(law_, H_ * U(2, 20));
            return yielded(h0, set_exact(h));
        }
        case Kind::at_h_open: {
            const S h0 = H_ * U(1, 20);
            return yielded(h0, set_exact(h_open_of(h0)));
        }
        case Kind::above_h_open: {
            const S h0 = H_ * U(1, 20);
            return yielded(h0, set_exact(float_advance(h_open_of(h0), 1 + int(g_() % 1000))));
        }
        case Kind::below_h_open: {
            const S h0 = H_ * U(1, 20);
            return yielded(h0, set_exact(float_advance(h_open_of(h0), -1 - int(g_() % 64))));
        }
        case Kind::count: break;
        }
        FAIL("unknown kind");
        return {};
    }

    const ContactLaw<S>& law_;
    std::mt19937_64 g_;
    S H_;      ///< Storåkers' yield overlap (the scale of the overlaps; h_y is 0 under net_force + branch)
    S floor_;  ///< smallest h0: h_y, or H_ / 100 when h_y = 0
};

// ---------------------------------------------------------------------------------------------------
// The paths taken.

const char* label_name(Regime r)
{
    switch (r) {
    case Regime::plastic: return "plastic";
    case Regime::unloading: return "unloading";
    case Regime::reloading: return "reloading";
    case Regime::open: return "open";
    default: return "virgin";
    }
}

/// The paths of the elastoplastic law that contact history \p c takes at overlap \p h (before update()).
template <class S> std::vector<std::string> paths_of(const ContactLaw<S>& law, const ContactHistory<S>& c, const S& h)
{
    std::vector<std::string> p;
    if (law.p.model != ContactModel::elastoplastic) {
        p.push_back(h > S(0) ? "loaded" : "not loaded");
        return p;
    }
    if (!c.yielded) {
        if (h < S(0)) p.push_back("virgin, h < 0");
        else if (h == S(0)) p.push_back("virgin, h = 0");
        else if (h < law.h_y) p.push_back("virgin elastic, 0 < h < h_y");
        else if (h == law.h_y) p.push_back("virgin yielding, h = h_y");
        else p.push_back("virgin yielding, h > h_y");
        return p;
    }
    const bool was_between = c.regime == Regime::unloading || c.regime == Regime::reloading;
    if (h >= c.h0) {
        p.push_back(h > c.h0 ? "yielded plastic, h > h0 (h0 raised)" : "yielded plastic, h = h0");
        if (was_between) p.push_back("reloaded past h0 from eq. (15)");
        if (c.regime == Regime::open) p.push_back("plastic straight from open");
        return p;
    }
    const S s = (c.h0 - h) / (law.delta_per_a0 * c.a0);
    const S h_open = unloading::opening_overlap(c.h0, law.p.p0, c.a0, law.p.E_star);
    if (h == h_open) p.push_back("h = h_open exactly");
    if (s >= S(1)) {
        p.push_back(s == S(1) ? "open, s = 1 exactly" : "open, s > 1");
        if (h <= S(0)) p.push_back("open at h <= 0");
        if (c.regime != Regime::open) p.push_back("opens now");
        return p;
    }
    const S x = unloading::x_of_s(s);
    if (unloading::closed_form(x)) {
        p.push_back("eq. (15) closed form, x^2 >= 1/16");
    } else {
        p.push_back("eq. (15) series, x^2 < 1/16");
        if (h <= boost::math::float_advance(h_open, 1000)) p.push_back("eq. (15) series, within 1000 ulp above h_open");
    }
    const char* dir = h > c.h_prev ? "h > h_prev" : h == c.h_prev ? "h = h_prev" : "h < h_prev";
    p.push_back(std::string("eq. (15) after label ") + label_name(c.regime) + ", " + dir);
    if (c.regime == Regime::plastic && c.h_prev == c.h0) p.push_back("eq. (15) after plastic at h_prev = h0");
    if (c.regime == Regime::open && c.h_prev <= h_open) p.push_back("eq. (15) after open at h_prev <= h_open");
    if (c.opened) p.push_back("eq. (15) after an earlier opening");
    return p;
}

/// The paths every generated state must reach for \p law.
template <class S> std::vector<std::string> required_paths(const ContactLaw<S>& law)
{
    if (law.p.model != ContactModel::elastoplastic) return {"loaded", "not loaded"};
    std::vector<std::string> r = {"virgin, h < 0",
                                  "virgin, h = 0",
                                  "virgin yielding, h > h_y",
                                  "yielded plastic, h > h0 (h0 raised)",
                                  "yielded plastic, h = h0",
                                  "reloaded past h0 from eq. (15)",
                                  "plastic straight from open",
                                  "h = h_open exactly",
                                  "open, s = 1 exactly",
                                  "open, s > 1",
                                  "open at h <= 0",
                                  "opens now",
                                  "eq. (15) closed form, x^2 >= 1/16",
                                  "eq. (15) series, x^2 < 1/16",
                                  "eq. (15) series, within 1000 ulp above h_open",
                                  "eq. (15) after plastic at h_prev = h0",
                                  "eq. (15) after open at h_prev <= h_open",
                                  "eq. (15) after an earlier opening"};
    for (const char* l : {"plastic", "unloading", "reloading", "open"})
        for (const char* d : {"h > h_prev", "h = h_prev", "h < h_prev"})
            r.push_back(std::string("eq. (15) after label ") + l + ", " + d);
    if (law.h_y > S(0)) {  // with h_y = 0 (net_force rule, branch radius, adhesion) every loaded contact yields
        r.push_back("virgin elastic, 0 < h < h_y");
        r.push_back("virgin yielding, h = h_y");
    }
    return r;
}

template <class S> S overlap_of(const ChainState<S>& st, std::size_t j) { return st.u[j - 1] - st.u[j]; }

/// Count the paths of contacts 1..n-1 of \p st and require each of required_paths() at least once.
template <class S> void require_every_path(const ContactLaw<S>& law, const ChainState<S>& st)
{
    std::map<std::string, long> count;
    for (std::size_t j = 1; j + 1 < st.hist.size(); ++j)
        for (const std::string& p : paths_of(law, st.hist[j], overlap_of(st, j))) ++count[p];
    for (const std::string& p : required_paths(law)) {
        INFO("path: " << p);
        CHECK(count[p] > 0);
    }
}

// ---------------------------------------------------------------------------------------------------
// The checks.

/// The kernel on [lo, hi) of a copy of \p st0 against update<Monitor>() per contact: with \p direct,
/// general_law_block() itself (the chain calls it for double only; for the other types, whose histories
/// are an array of structs, it calls update() per contact, and that is checked too), otherwise
/// particle_contact_forces(), the chain's entry.
template <bool Monitor, class S>
std::string kernel_against_update(const ChainModel<S>& md, const ChainState<S>& st0, std::size_t lo, std::size_t hi,
                                  bool direct)
{
    ChainState<S> st = st0;
    if (!direct) detail::particle_contact_forces<Monitor>(md, st, lo, hi);
    else if (md.pp.p.adhesion) detail::general_law_block<Monitor, true>(md.pp, st, lo, hi);
    else detail::general_law_block<Monitor, false>(md.pp, st, lo, hi);
    Diff d;
    for (std::size_t j = 0; j < st.f.size(); ++j) {
        if (lo <= j && j < hi) {
            ContactHistory<S> c = st0.hist[j];
            S k = untouched_k<S>();
            const S F = update<Monitor>(md.pp, c, overlap_of(st0, j), &k);
            d.num("f", j, st.f[j], F);
            d.num("k_rep", j, st.k_rep[j], Monitor ? k : st0.k_rep[j]);  // without Monitor, not written
            d.hist(j, st.hist[j], c);
        } else {
            d.num("f (outside [lo, hi))", j, st.f[j], st0.f[j]);
            d.num("k_rep (outside [lo, hi))", j, st.k_rep[j], st0.k_rep[j]);
            d.hist(j, st.hist[j], st0.hist[j]);
        }
    }
    for (std::size_t i = 0; i < st.u.size(); ++i) d.num("u", i, st.u[i], st0.u[i]);
    return d.report();
}

/// update<Monitor>() against branchwise_update<Monitor>() for contacts 1..n-1 of \p st0.
template <bool Monitor, class S> std::string update_against_branchwise(const ContactLaw<S>& law, const ChainState<S>& st0)
{
    Diff d;
    for (std::size_t j = 1; j + 1 < st0.hist.size(); ++j) {
        const S h = overlap_of(st0, j);
        ContactHistory<S> c = st0.hist[j], c_ref = st0.hist[j];
        S k = untouched_k<S>(), k_ref = untouched_k<S>();
        const S F = update<Monitor>(law, c, h, &k);
        const S F_ref = branchwise_update<Monitor>(law, c_ref, h, &k_ref);
        d.num("f", j, F, F_ref);
        d.num("k_rep", j, k, k_ref);
        d.hist(j, c, c_ref);
    }
    return d.report();
}

constexpr int n_particles = 700;  // contacts 1..699: two full blocks of 256 and part of a third

/// [lo, hi) with 1 <= lo <= hi <= n: the whole chain, one block exactly and one more contact, two blocks
/// exactly, ranges that start and end inside blocks, single contacts (the first, the last) and an empty one.
const std::vector<std::pair<std::size_t, std::size_t>> ranges = {
    {1, 700}, {1, 257}, {1, 258}, {2, 514}, {37, 650}, {200, 455}, {1, 2}, {699, 700}, {100, 101}, {350, 350}};

} // namespace

TEMPLATE_TEST_CASE("general_law_block gives the bits of update() for every contact of [lo, hi)", "[property]", double,
                   float128)
{
    using S = TestType;
    std::uint64_t seed = 20110577;
    for (const NamedLaw<S>& nl : general_laws<S>()) {
        INFO(nl.name);
        const ChainModel<S> md = chain_of(nl.law, n_particles);
        REQUIRE(!hertz_fast_path(md));
        const ChainState<S> st0 = Generator<S>(nl.law, seed++).state(n_particles);
        require_every_path(nl.law, st0);
        // The same with contacts 1..299 virgin: the blocks from lo = 1 and lo = 37 are all virgin and take
        // elastic_lanes() (for a law with h_y > 0, where 0 < h < h_y exists), the next ones not.
        const ChainState<S> st_virgin = Generator<S>(nl.law, seed++).state(n_particles, 300);
        if constexpr (std::is_same_v<S, double>) {
            if (nl.law.p.model == ContactModel::elastoplastic && nl.law.h_y > S(0)) {
                CHECK(detail::block_all_virgin(nl.law, st_virgin.u.data(), st_virgin.hist.flags.data(), 1, 257));
                CHECK(!detail::block_all_virgin(nl.law, st_virgin.u.data(), st_virgin.hist.flags.data(), 257, 513));
            }
        }
        for (const auto& [lo, hi] : ranges) {
            INFO("[lo, hi) = [" << lo << ", " << hi << ")");
            for (const bool direct : {true, false}) {
                INFO((direct ? "general_law_block()" : "particle_contact_forces()"));
                CHECK(kernel_against_update<false>(md, st0, lo, hi, direct) == "");
                CHECK(kernel_against_update<true>(md, st0, lo, hi, direct) == "");
                INFO("contacts 1..299 virgin");
                CHECK(kernel_against_update<false>(md, st_virgin, lo, hi, direct) == "");
                CHECK(kernel_against_update<true>(md, st_virgin, lo, hi, direct) == "");
            }
        }
    }
}

namespace {
/// general_law_lanes<Monitor>() on contacts [1, n) of a copy of \p st0, twice (mark[j - 1] for contact j);
/// the second pass against the first, for every array it writes.
template <bool Monitor, bool Adhesion>
std::string second_pass_against_first(const ContactLaw<double>& law, const ChainState<double>& st0)
{
    ChainState<double> st = st0;
    const std::size_t e = st.hist.size() - 1;
    std::vector<std::uint64_t> mark(e), mark1(e);
    const auto pass = [&](std::uint64_t* m) {
        return detail::general_law_lanes<Monitor, Adhesion>(law, st.u.data(), st.f.data(), st.k_rep.data(),
                                                            st.hist.flags.data(), st.hist.h0.data(), st.hist.a0.data(),
                                                            st.hist.h_prev.data(), 1, e, m);
    };
    const std::uint64_t any1 = pass(mark1.data());
    const ChainState<double> once = st;
    const std::uint64_t any2 = pass(mark.data());
    Diff d;
    d.val("the OR of the marks", 0, int(any2), int(any1));
    for (std::size_t j = 1; j < e; ++j) {
        d.num("f", j, st.f[j], once.f[j]);
        d.num("k_rep", j, st.k_rep[j], once.k_rep[j]);
        d.hist(j, st.hist[j], once.hist[j]);
        d.val("mark", j, int(mark[j - 1]), int(mark1[j - 1]));
    }
    return d.report();
}
} // namespace

TEST_CASE("general_law_lanes is idempotent: a second pass at the same overlaps writes the bits of the first",
          "[property]")
{
    // in_vectors() relies on it: a block that vectors do not fill takes its last vector as a second,
    // overlapping call (src/shockchain/chain.hpp).
    std::uint64_t seed = 20110599;
    for (const NamedLaw<double>& nl : general_laws<double>()) {
        if (nl.law.p.model != ContactModel::elastoplastic) continue;  // the kernel's model
        INFO(nl.name);
        const ChainState<double> st0 = Generator<double>(nl.law, seed++).state(n_particles);
        require_every_path(nl.law, st0);
        if (nl.law.p.adhesion) {
            CHECK(second_pass_against_first<false, true>(nl.law, st0) == "");
            CHECK(second_pass_against_first<true, true>(nl.law, st0) == "");
        } else {
            CHECK(second_pass_against_first<false, false>(nl.law, st0) == "");
            CHECK(second_pass_against_first<true, false>(nl.law, st0) == "");
        }
    }
}

TEMPLATE_TEST_CASE("update() gives the bits of the branchwise law it was rearranged from", "[property]", double,
                   float128)
{
    using S = TestType;
    std::uint64_t seed = 20110577;
    for (const NamedLaw<S>& nl : general_laws<S>()) {
        INFO(nl.name);
        const ChainState<S> st0 = Generator<S>(nl.law, seed++).state(n_particles);
        CHECK(update_against_branchwise<false>(nl.law, st0) == "");
        CHECK(update_against_branchwise<true>(nl.law, st0) == "");
    }
}

namespace {
template <class S> struct One {
    S f, k;
    ContactHistory<S> c;
};

/// The kernel on a chain of two particles: contact 1 at overlap exactly \p h.
template <class S> One<S> one_contact(const ContactLaw<S>& law, const ContactHistory<S>& c0, const S& h)
{
    const ChainModel<S> md = chain_of(law, 2);
    ChainState<S> st;
    st.u = {S(0), -h};
    REQUIRE(st.u[0] - st.u[1] == h);
    st.hist.assign(3, ContactHistory<S>{});
    st.hist.set(1, c0);
    st.f.assign(3, untouched_f<S>());
    st.k_rep.assign(3, untouched_k<S>());
    detail::particle_contact_forces<true>(md, st, 1, 2);
    return {st.f[1], st.k_rep[1], st.hist[1]};
}

template <class S> ContactHistory<S> yielded_at(const ContactLaw<S>& law, const S& h0, Regime r, const S& h_prev)
{
    using std::sqrt;
    ContactHistory<S> c;
    c.yielded = true;
    c.h0 = h0;
    c.a0 = sqrt(law.two_c2_R0 * h0);
    c.regime = r;
    c.opened = r == Regime::open;
    c.h_prev = h_prev;
    return c;
}
} // namespace

TEMPLATE_TEST_CASE("general_law_block on single contacts: the branches' closed forms and the label rule", "[unit]",
                   double, float128)
{
    using S = TestType;
    using std::sqrt;
    const ContactLaw<S> law = aluminium<S>(ContactModel::elastoplastic, false);
    const S E = law.p.E_star, hy = law.h_y;
    REQUIRE(hy > S(0));

    SECTION("virgin: separated at h <= 0, Hertz eq. (3) below h_y, yield at h_y")
    {
        for (const S& h : {S(0), -hy}) {
            const One<S> r = one_contact(law, ContactHistory<S>{}, h);
            CHECK(r.c.regime == Regime::separated);
            CHECK(r.f == S(0));
            CHECK(r.k == S(0));
            CHECK(r.c.h_prev == h);
        }
        const S h = boost::math::float_prior(hy);
        One<S> r = one_contact(law, ContactHistory<S>{}, h);
        CHECK(r.c.regime == Regime::elastic);
        CHECK(!r.c.yielded);
        CHECK(r.f == law.hertz_c * h * sqrt(h));
        CHECK(r.k == S(2) * E * sqrt(law.p.R0 * h));
        r = one_contact(law, ContactHistory<S>{}, hy);
        CHECK(r.c.regime == Regime::plastic);
        CHECK(r.c.yielded);
        CHECK(r.c.h0 == hy);
        CHECK(r.c.a0 == sqrt(law.two_c2_R0 * hy));  // eq. (9)
        CHECK(r.f == law.k * hy);                   // eq. (8)
        CHECK(r.k == S(2) * E * r.c.a0);
    }
    SECTION("yielded: plastic at and beyond h0 raises h0 and a0")
    {
        const S h0 = S(3) * hy, h = boost::math::float_next(h0);
        const One<S> r = one_contact(law, yielded_at(law, h0, Regime::unloading, h0 / S(2)), h);
        CHECK(r.c.regime == Regime::plastic);
        CHECK(r.c.h0 == h);
        CHECK(r.c.a0 == sqrt(law.two_c2_R0 * h));
        CHECK(r.f == law.k * h);
        CHECK(r.k == S(2) * E * r.c.a0);
    }
    SECTION("yielded: open at s = 1 exactly and below, h0 and a0 kept")
    {
        const auto [h0, h_s1] = at_s_one(law, S(4) * hy);
        for (const S& h : {h_s1, h_s1 / S(2), -hy}) {
            const ContactHistory<S> c0 = yielded_at(law, h0, Regime::unloading, h0 - (h0 - h_s1) / S(2));
            const One<S> r = one_contact(law, c0, h);
            CHECK(r.c.regime == Regime::open);
            CHECK(r.c.opened);
            CHECK(r.f == S(0));
            CHECK(r.k == S(0));
            CHECK(r.c.h0 == h0);
            CHECK(r.c.a0 == c0.a0);
            CHECK(r.c.h_prev == h);
        }
    }
    SECTION("yielded: eq. (15), labelled by the direction of h (plastic falls to unloading, open rises to reloading)")
    {
        const S h0 = S(3) * hy;
        const S delta = law.delta_per_a0 * sqrt(law.two_c2_R0 * h0);
        struct Row {
            Regime before;
            Regime rose, stayed, fell;
        };
        const Row rows[] = {{Regime::plastic, Regime::reloading, Regime::unloading, Regime::unloading},
                            {Regime::unloading, Regime::reloading, Regime::unloading, Regime::unloading},
                            {Regime::reloading, Regime::reloading, Regime::reloading, Regime::unloading},
                            {Regime::open, Regime::reloading, Regime::reloading, Regime::unloading}};
        for (const double s_target : {0.5, 1 - 1e-6}) {  // closed form; series (x^2 ~ 2e-6)
            const S h = h0 - S(s_target) * delta;
            for (const Row& row : rows) {
                const std::pair<S, Regime> cases[] = {
                    {h - delta / S(4), row.rose}, {h, row.stayed}, {h + (h0 - h) / S(2), row.fell}};
                for (const auto& [h_prev, label] : cases) {
                    INFO("s = " << s_target << ", before " << regime_name(row.before) << ", h_prev - h = " << (h_prev - h));
                    const ContactHistory<S> c0 = yielded_at(law, h0, row.before, h_prev);
                    const One<S> r = one_contact(law, c0, h);
                    const S s = (h0 - h) / (law.delta_per_a0 * c0.a0);
                    const S x = unloading::x_of_s(s);
                    REQUIRE(unloading::closed_form(x) == (s_target == 0.5));
                    CHECK(r.c.regime == label);
                    CHECK(r.c.opened == c0.opened);
                    CHECK(r.c.h0 == h0);
                    CHECK(r.c.a0 == c0.a0);
                    CHECK(r.c.h_prev == h);
                    CHECK(r.f == unloading::force(law.p.p0, c0.a0, law.A, x, s));  // eq. (15)
                    CHECK(r.k == S(2) * E * (c0.a0 * x));
                }
            }
        }
    }
}
