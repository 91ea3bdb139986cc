/// \file
/// The discrete energy identity of velocity Verlet (simulate.hpp) holds to the rounding of the scalar.
///
/// In exact arithmetic, with Q = KE - sum_b dt^2/(8 m_b) F_b^2 and v_b^{n+1/2} the half-step velocity,
///     Q_{n+1} - Q_n = sum_b v_b^{n+1/2} (F_b^n + F_b^{n+1}) dt/2                                 (*)
/// for any forces (eqs. (17)-(18) alone: KE_{n+1} - KE_n = m/2 [(v_h + a_{n+1})^2 - (v_h - a_n)^2],
/// a = F dt/(2m)). simulate() accumulates the right side with a probe called twice per step and reports
///     verlet_identity_rel = |(Q_K - Q_0) - W_trap| / max(sum |probe terms|, |Q_0|),
/// so the run's only departure from (*) is rounding. It is counted per step, with u = eps/2:
///   - two velocity updates per body, v <- fl(v + F dt/(2m)): each off by <= u |v|, which moves the
///     computed Q by m v e <= 2u KE_b; per step <= 4u KE (KE summed over bodies);
///   - two probe sums of N+1 products F_b v_b dt/2: <= (N+2) u sum_b |F_b v_b| dt/2 each;
///   - two accumulations W_trap += acc: <= u |W_trap| each (|W_trap| <= |Q_n - Q_0| <= KE_max + KE_0);
///   - the final and initial evaluations of Q (sums of N+1 terms): <= 2 (N+2) u KE_max.
/// With K steps, G = sum_steps sum_b |F_b v_b| dt and the normaliser >= |Q_0| = KE_0 (1 - O(dt^2)):
///     verlet_identity_rel <= k eps,  k = [4 K KE_max + (N+2) G + 2 K (KE_max + KE_0) + 2 (N+2) KE_max] / (2 KE_0).
/// Positions do not enter (*), so their rounding does not count. The hydraulic switch of
/// hydraulic.mode = until_stop changes F_H at one instant without work: the jump of Q it causes,
/// dt^2/(8M) (F_H,new^2 - F_H,old^2), is booked into W_trap by simulate(); a missing booking would
/// break (*) by that amount, which the test shows to be far above k eps, so the bound is sharp enough
/// to see it. k is a worst-case count (the rounding errors would have to add coherently); measured
/// values are 5e-4 .. 3e-3 of it (20 .. 120 eps in each scalar).

#include "chain_support.hpp"

#include <cmath>

using namespace shockchain;
using namespace shockchain::test::chain;

namespace {

struct Case {
    const char* name;
    std::vector<std::string> sets;
};

const std::vector<Case>& cases()
{
    static const std::vector<Case> c = {
        {"adhesion on, hydraulic always", {"adhesion.enabled=true", "hydraulic.mode=always"}},
        {"adhesion off, hydraulic always", {"adhesion.enabled=false", "hydraulic.mode=always"}},
        {"adhesion on, hydraulic until_stop", {"adhesion.enabled=true", "hydraulic.mode=until_stop"}},
        {"adhesion off, hydraulic until_stop", {"adhesion.enabled=false", "hydraulic.mode=until_stop"}},
    };
    return c;
}

} // namespace

TEMPLATE_TEST_CASE("discrete Verlet identity holds to a rounding count of eps of the scalar", "[property]", double,
                   long double, float128)
{
    using S = TestType;
    for (const Case& cs : cases()) {
        // 10 particles, the hammer stops after ~10 us of the 12 us run: until_stop switches the force off.
        Scene sc = Scene::from_toml(stopping_chain_toml(), "stopping chain");
        for (const auto& s : cs.sets) sc.set(s);
        const RunSetup<S> setup = make_setup<S>(sc);
        const auto& md = setup.model;
        const double dt = to_double(md.dt), M = to_double(md.M), P = to_double(md.P);
        const double ke0 = to_double(md.M * setup.v0 * setup.v0 / S(2));
        double ke_max = 0, power_max = 0, f0_after_stop = NAN;
        const FrameSink<S> sink = [&](const ChainModel<S>& mdl, const ChainState<S>& st, const Ledger<S>& L, int, double) {
            ke_max = std::max(ke_max, to_double(L.ke_particles + L.ke_hammer));
            double p = std::abs(to_double(st.FH * st.vH));
            for (std::size_t i = 0; i < st.v.size(); ++i) p += std::abs(to_double(st.F[i] * st.v[i]));
            power_max = std::max(power_max, p);
            if (std::isnan(f0_after_stop) && !st.hydraulic_on && mdl.hydraulic == HydraulicMode::until_stop)
                f0_after_stop = to_double(st.f[0]);
        };
        const RunSummary r = simulate<S>(BackendKind::reference, setup, sink, nullptr, nullptr);
        // Frames come every out_every steps: between two of them KE can rise by at most power_max times
        // the interval (and the power by a like relative amount, which the factor 2 on G covers).
        const double K = static_cast<double>(r.steps), n = md.n;
        const double ke_bound = ke_max + power_max * static_cast<double>(setup.out_every) * dt;
        const double G = 2 * K * dt * power_max;
        const double k = (4 * K * ke_bound + (n + 2) * G + 2 * K * (ke_bound + ke0) + 2 * (n + 2) * ke_bound) / (2 * ke0);
        const double measured = r.verlet_identity_rel / to_double(eps<S>());
        INFO(precision_name<S>() << ", " << cs.name << ": " << r.steps << " steps, verlet_identity_rel = "
                                 << r.verlet_identity_rel << " = " << measured << " eps; bound k = " << k
                                 << " eps (measured/k = " << measured / k << ")");
        CHECK(std::isfinite(r.verlet_identity_rel));
        CHECK(measured <= k);
        if (md.hydraulic == HydraulicMode::until_stop) {
            // The run exercised the switch, and a missing booking of its Q jump would show.
            REQUIRE(std::isfinite(r.hammer_stop_time_s));
            REQUIRE(std::isfinite(f0_after_stop));
            const double booking = dt * dt / (8 * M) * std::abs(P * (P - 2 * f0_after_stop)) / ke0;
            INFO("Q jump of the hydraulic switch: " << booking << " relative = " << booking / to_double(eps<S>())
                                                    << " eps");
            CHECK(booking > 100 * k * to_double(eps<S>()));
        }
    }
}
