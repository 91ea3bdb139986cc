#pragma once
/// \file
/// The fast backend's whole step for the Hertz chain: verlet_step() (chain.hpp, eqs. (17)-(18)) with the
/// energy audit's two probes and the StepScan of the observers (observers.hpp), the scan's five passes over
/// the particles folded into the step's net-force loop. Every value is computed by
/// the operations of the reference, in its order: the elementwise updates are the same expressions, the
/// power sums keep EnergyAudit::power_sum()'s four interleaved partial sums, and the scan holds maxima, a
/// finiteness test and a first index, which no order changes. So the state, the ledger and every
/// observer's result have the reference's bits; tests/fast/ checks it on every scene it takes.

#include "shockchain/fast/chain_kernel.hpp"
#include "shockchain/observers.hpp"

#include <algorithm>
#include <cmath>

namespace shockchain::fast {

/// Whether fused_step() takes the step of \p md: the chains of the branch-free Hertz loop.
template <class S> bool fused_step_applies(const ChainModel<S>& md) { return hertz_loop(md); }

/// Maxima of the net-force loop of fused_step().
template <class S> struct NetScan {
    S f_max, k_max, a_max;  ///< largest f_j (j = 0..N, at least 0), k_i + k_{i+1}, |F_i|
    S zero;                 ///< \f$\sum_i 0 \cdot F_i\f$: \f$\pm 0\f$ when every \f$F_i\f$ is finite, NaN otherwise
};

/// The net forces \f$F_i = f_i - f_{i+1}\f$ of the \p n particles into \p F, with their NetScan.
template <class S>
NetScan<S> net_forces_scan(const S* __restrict f, const S* __restrict k, S* __restrict F, std::size_t n)
{
    using std::abs;
    S f_max = std::max(S(0), f[n]), k_max = S(0), a_max = S(0), z = S(0);
    // The loop is written twice: the reductions are OpenMP's for double only (and a lambda body would
    // hide the reduction variables from `omp simd`).
    if constexpr (std::is_floating_point_v<S>) {
#pragma omp simd reduction(max : f_max, k_max, a_max) reduction(+ : z)
        for (std::size_t i = 0; i < n; ++i) {
            const S Fi = f[i] - f[i + 1];
            F[i] = Fi;
            const S kp = k[i] + k[i + 1], aF = abs(Fi);
            f_max = f_max < f[i] ? f[i] : f_max;  // std::max(f_max, f[i]), in the form gcc vectorises
            k_max = k_max < kp ? kp : k_max;
            a_max = a_max < aF ? aF : a_max;
            z += S(0) * Fi;
        }
    } else {
        for (std::size_t i = 0; i < n; ++i) {
            const S Fi = f[i] - f[i + 1];
            F[i] = Fi;
            const S kp = k[i] + k[i + 1], aF = abs(Fi);
            f_max = f_max < f[i] ? f[i] : f_max;  // std::max(f_max, f[i]), in the form gcc vectorises
            k_max = k_max < kp ? kp : k_max;
            a_max = a_max < aF ? aF : a_max;
            z += S(0) * Fi;
        }
    }
    return {f_max, k_max, a_max, z};
}

/// The first \f$i\f$ with \f$|x_i| = m\f$, \p n - 1 if none: first_abs_max() given the maximum, searched
/// in blocks of eight that are tested in vector instructions.
template <class S> std::size_t first_abs_equal(const S* x, std::size_t n, const S& m)
{
    using std::abs;
    std::size_t i = 0;
    if constexpr (std::is_floating_point_v<S>) {
        for (; i + 8 <= n; i += 8) {
            int hits = 0;
#pragma omp simd reduction(+ : hits)
            for (std::size_t l = 0; l < 8; ++l) hits += abs(x[i + l]) == m;
            if (hits) break;
        }
    }
    for (; i + 1 < n; ++i)
        if (abs(x[i]) == m) return i;
    return n - 1;
}

/// One step of the chain \p md (hertz_loop()), as verlet_step<true>() with \p audit's probe, followed by
/// scan_step() into \p sc. Returns whether the hydraulic force was removed in this step.
template <class S> bool fused_step(const ChainModel<S>& md, ChainState<S>& st, EnergyAudit<S>& audit, StepScan<S>& sc)
{
    using std::abs;
    const std::size_t n = static_cast<std::size_t>(md.n);
    const S half_dt = md.dt / S(2), kick = half_dt / md.m;

    // 1. Half kick and drift, eq. (18), and the power of the old forces at the half-step velocities.
    for (std::size_t i = 0; i < n; ++i) {
        st.v[i] += st.F[i] * kick;
        st.u[i] += st.v[i] * md.dt;
    }
    if (md.hammer) {
        st.vH += st.FH * half_dt / md.M;
        st.uH += st.vH * md.dt;
    }
    audit.add_half_step(EnergyAudit<S>::power_sum(st.F.data(), st.v.data(), n), st);

    // 2. Contact forces: the particle contacts by Backend's Hertz loop (eq. (3)), tool and wall by update().
    Backend::particle_contact_forces<true>(md, st);
    st.f[0] = md.hammer ? update<true>(md.tool, st.hist[0], st.uH - st.u[0], &st.k_rep[0]) : S(0);
    st.f[n] = md.wall ? update<true>(md.wall_law, st.hist[n], st.u[n - 1], &st.k_rep[n]) : S(0);
    st.FH = (st.hydraulic_on ? md.P : S(0)) - st.f[0];

    // 3. Net forces with the scan's maxima in the same loop.
    S* F = st.F.data();
    const NetScan<S> ns = net_forces_scan(st.f.data(), st.k_rep.data(), F, n);

    // 4. The power of the new forces at the half-step velocities, then the closing half kick, eq. (17).
    audit.add_half_step(EnergyAudit<S>::power_sum(F, st.v.data(), n), st);
    for (std::size_t i = 0; i < n; ++i) st.v[i] += F[i] * kick;
    if (md.hammer) st.vH += st.FH * half_dt / md.M;
    ++st.step;
    const bool switched = md.hammer && hydraulic_switch_off(md, st);

    sc.finite = ns.zero == S(0) && is_finite(st.FH) && is_finite(st.uH) && is_finite(st.vH);
    sc.k_pair_max = ns.k_max;
    sc.f_max = ns.f_max;
    sc.front = first_abs_equal(F, n, ns.a_max);
    return switched;
}

} // namespace shockchain::fast
