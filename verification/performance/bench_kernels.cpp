/// Google Benchmark targets (issue 6): contact-law evaluations per second per regime and precision,
/// and whole-run throughput of the chain kernels for N = 100 ... 10^6. These call the same functions
/// as `shockchain run` (update(), verlet_step()); build with -DSHOCKCHAIN_BENCHMARKS=ON and run
/// `build/verification/performance/bench_kernels`.
#include "shockchain/f128_arith.hpp"
#include "shockchain/simulate.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <vector>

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
/// The general-law kernel of the chain on its plastic or unloading branch only: a chain of 257 particles
/// whose 256 particle contacts first load plastically to h0_j = 1 um (1 + j/512), then (unloading case)
/// sit between the opening overlap and h0, x^2 >= 1/16 (the closed form of eq. (15)); one iteration is
/// particle_contact_forces() over the 256 contacts at fixed positions (the vectorised pass of
/// general_law_lanes(); at h = h0 a plastic contact stays plastic). Items: contact evaluations.
void block_kernel(benchmark::State& state)
{
    const bool unload = state.range(0) == case_unloading;
    Scene sc;
    sc.set("chain.count=257");
    sc.set("hammer.energy_J_per_g=1");
    sc.set(std::string("adhesion.enabled=") + (state.range(1) != 0 ? "true" : "false"));
    RunSetup<double> r = make_setup<double>(sc);
    ChainState<double> st = initial_state(r.model, r.v0, r.v_first);
    const std::size_t n = st.u.size();
    const auto set_overlaps = [&](double scale) {  // h_j = u_{j-1} - u_j = scale * h0_j, with u_{n-1} = 0
        st.u[n - 1] = 0;
        for (std::size_t j = n - 1; j >= 1; --j) st.u[j - 1] = st.u[j] + scale * 1e-6 * (1 + double(j) / 512);
    };
    set_overlaps(1.0);
    detail::particle_contact_forces<false>(r.model, st, 1, n);  // plastic: h0_j set
    if (unload) {
        set_overlaps(0.9995);  // h0 - h = 5e-4 h0, well inside the branch (s << 1)
        detail::particle_contact_forces<false>(r.model, st, 1, n);
    }
    for (std::size_t j = 1; j < n; ++j) {
        const ContactHistory<double>& c = st.hist[j];
        const double s = (c.h0 - (st.u[j - 1] - st.u[j])) / (r.model.pp.delta_per_a0 * c.a0);
        const bool ok = unload ? (c.regime == Regime::unloading || c.regime == Regime::reloading) &&
                                     unloading::closed_form(unloading::x_of_s(s))
                               : c.regime == Regime::plastic;
        if (!ok) {
            state.SkipWithError("block_kernel: the contacts are not on the intended branch");
            return;
        }
    }
    for (auto _ : state) {
        detail::particle_contact_forces<false>(r.model, st, 1, n);
        benchmark::ClobberMemory();
    }
    benchmark::DoNotOptimize(st.f.data());
    state.SetItemsProcessed(state.iterations() * static_cast<long long>(n - 1));
}

#ifdef SHOCKCHAIN_FAST_F128
/// One float128 addition (arg 0) or multiplication (arg 1) in a chain of 1024 dependent ones: libgcc's
/// routine (`__real___addtf3`, `__real___multf3`; arg 0) or src/shockchain/f128_arith.cpp's (the operators,
/// which the linker sends there; arg 1). Items: operations; the time per item is the latency of one.
void f128_op(benchmark::State& state)
{
    const bool mul = state.range(0) == 1, ours = state.range(1) == 1;
    std::vector<__float128> a(1024);
    for (std::size_t i = 0; i < a.size(); ++i) a[i] = (i % 2 == 0 ? 1 : -1) * (1 + static_cast<__float128>(i) / 4096);
    if (mul)
        for (std::size_t i = 0; i < a.size(); ++i) a[i] = a[i] < 0 ? 1 / -a[i] : a[i];  // products stay near 1
    for (auto _ : state) {
        __float128 acc = 1;
        for (const __float128 x : a) {
            if (mul) acc = ours ? acc * x : __real___multf3(acc, x);
            else acc = ours ? acc + x : __real___addtf3(acc, x);
        }
        benchmark::DoNotOptimize(acc);
    }
    state.SetItemsProcessed(state.iterations() * 1024);
}
BENCHMARK(f128_op)->Name("f128")->ArgsProduct({{0, 1}, {0, 1}});
#endif

/// Throughput floor of the unit every contact evaluation waits on: vector division and square root over
/// 1024 doubles in L1, the loop g++ makes of them with -march=native. Items: elements.
void floor_div(benchmark::State& state)
{
    std::vector<double> a(1024, 1.2345), b(1024, 0.98765), c(1024);
    for (auto _ : state) {
        for (std::size_t i = 0; i < a.size(); ++i) c[i] = a[i] / b[i];
        benchmark::ClobberMemory();
    }
    benchmark::DoNotOptimize(c.data());
    state.SetItemsProcessed(state.iterations() * 1024);
}
void floor_sqrt(benchmark::State& state)
{
    std::vector<double> a(1024, 1.2345), c(1024);
    for (auto _ : state) {
        for (std::size_t i = 0; i < a.size(); ++i) c[i] = std::sqrt(a[i]);
        benchmark::ClobberMemory();
    }
    benchmark::DoNotOptimize(c.data());
    state.SetItemsProcessed(state.iterations() * 1024);
}

/// One call of a scalar helper over 256 arguments like those of the unloading branch (s in (0, 1),
/// x = sqrt((1 - s)(1 + s))): the limb kernels (sqrt_rn(), atan2_q1(); src/shockchain/limb_kernels.hpp)
/// against the library routines they replace (Boost's sqrt and atan2 for mp50, libquadmath's sqrtq
/// and atan2q for float128). Items: calls.
enum Fn : long { fn_sqrt_rn, fn_sqrt, fn_atan2_q1, fn_atan2 };
template <class S> void scalar_fn(benchmark::State& state)
{
    const Fn f = static_cast<Fn>(state.range(0));
    std::vector<S> s(256), x(256), out(256);
    for (std::size_t i = 0; i < s.size(); ++i) {
        s[i] = S(static_cast<int>(i) + 1) / S(258) + S(i) * eps<S>() * S(1000);
        x[i] = sqrt_rn((S(1) - s[i]) * (S(1) + s[i]));
    }
    using std::atan2;
    using std::sqrt;
    for (auto _ : state) {
        for (std::size_t i = 0; i < s.size(); ++i) {
            switch (f) {
            case fn_sqrt_rn: out[i] = sqrt_rn(s[i]); break;
            case fn_sqrt: out[i] = sqrt(s[i]); break;
            case fn_atan2_q1: out[i] = atan2_q1(x[i], s[i]); break;
            case fn_atan2: out[i] = atan2(x[i], s[i]); break;
            }
        }
        benchmark::ClobberMemory();
    }
    benchmark::DoNotOptimize(out.data());
    state.SetItemsProcessed(state.iterations() * 256);
}
} // namespace

BENCHMARK_TEMPLATE(scalar_fn, float128)->Name("scalar/float128")->DenseRange(fn_sqrt_rn, fn_atan2);
BENCHMARK_TEMPLATE(scalar_fn, mp50)->Name("scalar/mp50")->DenseRange(fn_sqrt_rn, fn_atan2);
BENCHMARK(block_kernel)->Name("block/double")->ArgsProduct({{case_plastic, case_unloading}, {0, 1}});
BENCHMARK(floor_div)->Name("floor/div");
BENCHMARK(floor_sqrt)->Name("floor/sqrt");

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
