/// \file
/// advance() (src/shockchain/chain.hpp), the diagnostics-free loop of `shockchain bench`, against
/// verlet_step(), the loop of `shockchain run`: it only rearranges loops (the closing and opening half
/// kicks of consecutive steps in one loop; time-skewed tiles), never an operation, so the states must
/// agree in every bit, in every scalar type. Tiles far smaller than the defaults put many tile and
/// sweep boundaries inside short chains; a chain longer than the default tile width checks the defaults.
/// Exact equality (no tolerance) is the claim: any reordering of an addition would show here.

#include "chain_support.hpp"

#include <string>
#include <vector>

using namespace shockchain;
using namespace shockchain::test::chain;

namespace {

/// Every number of the state and of each contact's history, exactly.
template <class S> void require_same_state(const ChainState<S>& a, const ChainState<S>& b)
{
    REQUIRE(a.step == b.step);
    REQUIRE(a.uH == b.uH);
    REQUIRE(a.vH == b.vH);
    REQUIRE(a.FH == b.FH);
    REQUIRE(a.u.size() == b.u.size());
    for (std::size_t i = 0; i < a.u.size(); ++i) {
        INFO("particle " << i);
        REQUIRE(a.u[i] == b.u[i]);
        REQUIRE(a.v[i] == b.v[i]);
        REQUIRE(a.F[i] == b.F[i]);
    }
    for (std::size_t j = 0; j < a.f.size(); ++j) {
        INFO("contact " << j);
        REQUIRE(a.f[j] == b.f[j]);
        REQUIRE(a.hist[j].regime == b.hist[j].regime);
        REQUIRE(a.hist[j].yielded == b.hist[j].yielded);
        REQUIRE(a.hist[j].opened == b.hist[j].opened);
        REQUIRE(a.hist[j].h0 == b.hist[j].h0);
        REQUIRE(a.hist[j].a0 == b.hist[j].a0);
        REQUIRE(a.hist[j].h_prev == b.hist[j].h_prev);
    }
}

struct Case {
    const char* name;
    std::vector<std::string> sets;
    long long steps;
};

/// The bench cases and the chain ends they exercise (hammer + tool contact, wall contact, neither).
const std::vector<Case>& cases()
{
    static const std::vector<Case> c = {
        // the paper scene's law (elastoplastic, adhesion), hammer and wall: every regime within 3000 steps
        {"paper, 17 particles", {"chain.count=17", "hammer.energy_J_per_g=1"}, 3000},
        {"paper without adhesion, 2 particles", {"chain.count=2", "hammer.energy_J_per_g=1", "adhesion.enabled=false"}, 500},
        // the Hertz fast path without ends (the bench's hertz-chain case) and with both ends
        {"hertz chain, free ends",
         {"chain.count=40", "chain.first_velocity_m_per_s=10", "hammer.enabled=false", "wall.enabled=false",
          "contact.model=hertz", "adhesion.enabled=false", "time.dt_s=2.3e-9"},
         1500},
        {"hertz, hammer and wall", {"chain.count=23", "hammer.energy_J_per_g=1", "contact.model=hertz", "adhesion.enabled=false"}, 2000},
    };
    return c;
}

} // namespace

TEMPLATE_TEST_CASE("advance() gives the bits of verlet_step() per step", "[property]", double, float128)
{
    using S = TestType;
    const std::vector<AdvanceTiling> tilings = {{}, {8, 3}, {5, 2}, {3, 1}, {64, 31}};
    for (const Case& cs : cases()) {
        Scene sc;
        for (const auto& s : cs.sets) sc.set(s);
        const RunSetup<S> r = make_setup<S>(sc);
        const ChainState<S> st0 = initial_state(r.model, r.v0, r.v_first);
        ChainState<S> ref = st0;
        for (long long k = 0; k < cs.steps; ++k) verlet_step<false>(r.model, ref, [](const ChainState<S>&) {});
        // The run loop's monitor variant moves the state identically (it adds only the stiffnesses).
        ChainState<S> mon = st0;
        for (long long k = 0; k < cs.steps; ++k) verlet_step<true>(r.model, mon, [](const ChainState<S>&) {});
        {
            INFO(cs.name << ": verlet_step<true>");
            require_same_state(ref, mon);
        }
        for (const AdvanceTiling& tl : tilings) {
            INFO(cs.name << ": tile width " << tl.width << ", " << tl.steps << " steps per sweep");
            ChainState<S> st = st0;
            advance(r.model, st, cs.steps, tl);
            require_same_state(ref, st);
            // Split calls (each call opens with a lone half kick and closes with one) agree too.
            ChainState<S> split = st0;
            advance(r.model, split, cs.steps / 3, tl);
            advance(r.model, split, cs.steps - cs.steps / 3, tl);
            require_same_state(ref, split);
        }
        if (std::string(cs.name).rfind("paper, ", 0) == 0) {
            // The comparison covered the history branches: some contact has yielded and is on eq. (15).
            bool unloading = false;
            for (std::size_t j = 0; j < ref.hist.size(); ++j) {
                const ContactHistory<S> h = ref.hist[j];
                unloading = unloading || (h.yielded && (h.regime == Regime::unloading || h.regime == Regime::reloading));
            }
            REQUIRE(unloading);
        }
    }
}

TEST_CASE("advance() on a chain longer than the default tile width", "[property]")
{
    Scene sc;
    for (const char* s : {"chain.count=9000", "chain.first_velocity_m_per_s=10", "hammer.enabled=false",
                          "wall.enabled=false", "contact.model=hertz", "adhesion.enabled=false", "time.dt_s=2.3e-9"})
        sc.set(s);
    const RunSetup<double> r = make_setup<double>(sc);
    ChainState<double> ref = initial_state(r.model, r.v0, r.v_first);
    ChainState<double> st = ref;
    // The particles move apart from t = 0 only at the struck end; 100 steps cross 3 default tiles x 3 sweeps.
    for (int k = 0; k < 100; ++k) verlet_step<false>(r.model, ref, [](const ChainState<double>&) {});
    advance(r.model, st, 100);
    require_same_state(ref, st);
    // A state that moved: the struck particle has passed its velocity on.
    REQUIRE(ref.v[0] < 10.0);
}

TEST_CASE("advance() refuses a tiling whose skew would overtake the tile", "[unit]")
{
    Scene sc;
    sc.set("chain.count=4");
    sc.set("hammer.energy_J_per_g=1");
    const RunSetup<double> r = make_setup<double>(sc);
    ChainState<double> st = initial_state(r.model, r.v0, r.v_first);
    REQUIRE_THROWS_AS(advance(r.model, st, 10, AdvanceTiling{6, 3}), std::invalid_argument);
    REQUIRE_NOTHROW(advance(r.model, st, 10, AdvanceTiling{7, 3}));
}
