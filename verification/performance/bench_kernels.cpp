/// Google Benchmark targets (issue 6): contact-law evaluations per second per regime and precision,
/// and whole-run throughput of the chain kernels for N = 100 ... 10^6. These call the same functions
/// as `shockchain run` (update(), verlet_step()); build with -DSHOCKCHAIN_BENCHMARKS=ON and run
/// `build/verification/performance/bench_kernels`.
#include "shockchain/simulate.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>

using namespace shockchain;

namespace {
enum Case : long { case_elastic, case_plastic, case_unloading };

/// One overlap path inside a regime: elastic below h_y, plastic above it (rising), unloading
/// between the opening overlap and h0 (falling and rising around a fixed h0 = 1 um).
template <class S> void law_eval(benchmark::State& state)
{
    const Case c = static_cast<Case>(state.range(0));
    const bool adh = state.range(1) != 0;
    Scene sc;
    sc.set(std::string("adhesion.enabled=") + (adh ? "true" : "false"));
    const ContactLaw<S> law = scene_law<S>(sc, PairType::particle_particle);
    ContactHistory<S> hist;
    const S hy = law.h_y;
    const S h0 = lit<S>("1e-6");
    const int n = 256;
    std::vector<S> path(n);
    for (int i = 0; i < n; ++i) {
        const S f = S(i) / S(n);
        path[static_cast<std::size_t>(i)] = c == case_elastic ? hy * (S(1) + f) / S(3)
                                           : c == case_plastic ? h0 * (S(1) + f)
                                                          : h0 - law.delta_per_a0 * storakers::contact_radius(law.p.c2, law.p.R0, h0) * (f * S(9) / S(10));
    }
    if (c == case_unloading) update(law, hist, h0);
    std::size_t i = 0;
    S acc = S(0);
    for (auto _ : state) {
        acc += update(law, hist, path[i]);
        i = (i + 1) % static_cast<std::size_t>(n);
        if (c == case_plastic && i == 0) hist = ContactHistory<S>{};  // keep it rising
    }
    benchmark::DoNotOptimize(acc);
    state.SetItemsProcessed(state.iterations());
}

/// Whole-run throughput: one benchmark iteration is one verlet_step() (the run loop), or
/// \p advance_steps steps of advance() (the bench loop) when that is > 0.
template <class S> void chain_run(benchmark::State& state, bool hertz, long long advance_steps = 0)
{
    Scene sc;
    sc.set("chain.count=" + std::to_string(state.range(0)));
    if (hertz)
        for (const char* kv : {"chain.first_velocity_m_per_s=10", "hammer.enabled=false", "wall.enabled=false",
                               "contact.model=hertz", "adhesion.enabled=false", "time.dt_s=2.3e-9"})
            sc.set(kv);
    else
        sc.set("hammer.energy_J_per_g=1");
    RunSetup<S> r = make_setup<S>(sc);
    ChainState<S> st = initial_state(r.model, r.v0, r.v_first);
    if (advance_steps > 0)
        for (auto _ : state) advance(r.model, st, advance_steps);
    else
        for (auto _ : state) verlet_step<false>(r.model, st, [](const ChainState<S>&) {});
    benchmark::DoNotOptimize(st.u.data());
    state.SetItemsProcessed(state.iterations() * state.range(0) * std::max(advance_steps, 1LL));  // particle-steps
}
} // namespace

#define LAW(S, name)                                                                                            \
    BENCHMARK_TEMPLATE(law_eval, S)->Name("law/" name)->ArgsProduct({{case_elastic, case_plastic, case_unloading}, {0, 1}})
LAW(double, "double");
LAW(long double, "long-double");
LAW(float128, "float128");
LAW(mp50, "mp50");

void hertz_chain(benchmark::State& s) { chain_run<double>(s, true); }
void paper_chain(benchmark::State& s) { chain_run<double>(s, false); }
void hertz_chain_advance(benchmark::State& s) { chain_run<double>(s, true, 64); }
BENCHMARK(hertz_chain)->RangeMultiplier(10)->Range(100, 1000000);
BENCHMARK(hertz_chain_advance)->RangeMultiplier(10)->Range(100, 1000000);
BENCHMARK(paper_chain)->RangeMultiplier(10)->Range(100, 1000000);

BENCHMARK_MAIN();
