#pragma once
/// \file
/// The one-dimensional chain of Figure 2 of \cite shoaib2011 : a rigid dynamic load (hammer + compaction
/// tool) of mass \f$M\f$, \f$N\f$ identical spheres numbered from the compaction end, a fixed steel wall at the
/// dead end; integrated by the central-difference scheme of eqs. (17)-(18).
///
/// Positions are kept as displacements from the initial configuration, in which every contact touches
/// with overlap exactly zero (absolute coordinates would leave +-1-ulp overlaps that, with adhesion,
/// snap together at t = 0). Contact \f$j\f$ (\f$0..N\f$) joins body \f$j-1\f$ and body \f$j\f$, body \f$-1\f$
/// being the hammer and body \f$N\f$ the wall: \f$h_j = u_{j-1} - u_j\f$, compression positive; the net
/// force on particle \f$i\f$ is \f$\bar F_i = f_i - f_{i+1}\f$ (positive along \f$x\f$, towards the dead end).

#include "shockchain/contact/regime.hpp"
#include "shockchain/scalar_math.hpp"
#include "shockchain/timestep_eq19.hpp"

#include <algorithm>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace shockchain {

/// When the hydraulic force acts on the hammer (docs/ambiguities.md A5).
enum class HydraulicMode : std::uint8_t { always, until_stop, never };

/// Constant data of a chain.
template <class S> struct ChainModel {
    int n = 0;                  ///< number of particles
    S m;                        ///< particle mass [kg]
    bool hammer = true;         ///< a hammer + tool body drives contact 0
    bool wall = true;           ///< a fixed wall closes contact N
    S M;                        ///< hammer + tool mass [kg]
    S P;                        ///< hydraulic force p A [N]
    HydraulicMode hydraulic = HydraulicMode::always;
    ContactLaw<S> pp, tool, wall_law;
    S dt;                       ///< time step [s]
};

/// State of a chain at a full time step.
template <class S> struct ChainState {
    std::vector<S> u, v, F;                 ///< particle displacement [m], velocity [m/s], net force [N]
    S uH = S(0), vH = S(0), FH = S(0);      ///< hammer displacement, velocity, net force
    std::vector<ContactHistory<S>> hist;    ///< per contact, 0..N
    std::vector<S> f;                       ///< contact force [N], 0..N
    std::vector<S> k_rep;                   ///< repulsive contact stiffness [N/m] (stability monitor), 0..N
    bool hydraulic_on = true;
    long long step = 0;
};

/// Overlap of contact \p j [m]: with the centre distance \f$I_{12}\f$ of eq. (12),
/// \f$h = R_1 + R_2 - I_{12}\f$ (eq. (13) on the unloading branch). In displacements from the touching
/// initial configuration this is \f$h_j = u_{j-1} - u_j\f$ exactly, with no absolute coordinates.
template <class S> S overlap(const ChainModel<S>& md, const ChainState<S>& st, int j)
{
    if (j == 0) return md.hammer ? st.uH - st.u[0] : S(0);
    if (j == md.n) return md.wall ? st.u[static_cast<std::size_t>(md.n - 1)] : S(0);
    return st.u[static_cast<std::size_t>(j - 1)] - st.u[static_cast<std::size_t>(j)];
}

/// Law of contact \p j.
template <class S> const ContactLaw<S>& law_of(const ChainModel<S>& md, int j)
{
    return j == 0 ? md.tool : (j == md.n ? md.wall_law : md.pp);
}

/// Whether contact \p j exists in this chain.
template <class S> bool contact_active(const ChainModel<S>& md, int j)
{
    return (j > 0 && j < md.n) || (j == 0 && md.hammer) || (j == md.n && md.wall);
}

/// "Model only what a scene needs": whether the particle contacts take the Hertz fast path. A Hertz-only chain without adhesion takes a branch-free loop over
/// the particle contacts (no history, no regime bookkeeping; it vectorises); its arithmetic is that of
/// update() for ContactModel::hertz, so both give bitwise identical forces. The regime labels of those
/// contacts are refreshed by refresh_regimes() before they are written out.
template <class S> bool hertz_fast_path(const ChainModel<S>& md)
{
    return md.pp.p.model == ContactModel::hertz && !md.pp.p.adhesion;
}

/// Set the regime labels that the Hertz fast path does not maintain.
template <class S> void refresh_regimes(const ChainModel<S>& md, ChainState<S>& st)
{
    if (!hertz_fast_path(md)) return;
    for (std::size_t j = 1; j < static_cast<std::size_t>(md.n); ++j) {
        const S h = st.u[j - 1] - st.u[j];
        st.hist[j].regime = h > S(0) ? Regime::elastic : Regime::separated;
        st.hist[j].h_prev = h;
    }
}

namespace detail {
/// The particle contacts \f$j \in [lo, hi)\f$ of the general law (not the Hertz fast path), in blocks;
/// see particle_contact_forces().
template <bool Monitor, bool Adhesion, class S>
void general_law_block(const ContactLaw<S>& pp, ChainState<S>& st, std::size_t lo, std::size_t hi)
{
    constexpr std::size_t block = 256;
    // Plastic contacts: overlap, index; a0, force, stiffness. Unloading ones: overlap, h0, a0, index; s, x, force, stiffness.
    S hp[block], a0p[block], fp[block], kp[block];
    S hu[block], h0u[block], a0u[block], su[block], xu[block], fu[block], ku[block];
    std::uint32_t jp[block], ju[block];
    for (std::size_t b = lo; b < hi; b += block) {
        const std::size_t e = std::min(hi, b + block);
        std::size_t mp = 0, mu = 0;
        for (std::size_t j = b; j < e; ++j) {
            const S h = st.u[j - 1] - st.u[j];
            ContactHistory<S>& c = st.hist[j];
            const Pending p = update_deferred<Monitor>(pp, c, h, st.f[j], &st.k_rep[j]);
            // Append j to its list without a branch: write the slot, advance the count if it belongs there.
            hp[mp] = h;
            jp[mp] = static_cast<std::uint32_t>(j);
            mp += p == Pending::plastic;
            hu[mu] = h;
            h0u[mu] = c.h0;
            a0u[mu] = c.a0;
            ju[mu] = static_cast<std::uint32_t>(j);
            mu += p == Pending::unloading;
        }
        for (std::size_t k = 0; k < mp; ++k) plastic_values<Adhesion, Monitor>(pp, hp[k], a0p[k], fp[k], kp[k]);
        for (std::size_t k = 0; k < mu; ++k)
            unloading_values<Adhesion, Monitor>(pp, hu[k], h0u[k], a0u[k], su[k], xu[k], fu[k], ku[k]);
        for (std::size_t k = 0; k < mp; ++k) {
            const std::size_t j = jp[k];
            st.hist[j].a0 = a0p[k];
            st.f[j] = fp[k];
            if constexpr (Monitor) st.k_rep[j] = kp[k];
        }
        for (std::size_t k = 0; k < mu; ++k) {
            const std::size_t j = ju[k];
            st.f[j] = fu[k];
            if constexpr (Monitor) st.k_rep[j] = ku[k];
            if (needs_fixup(su[k], xu[k])) unloading_fixup<Monitor>(pp, st.hist[j], su[k], xu[k], st.f[j], &st.k_rep[j]);
        }
    }
}

/// Forces of the particle contacts \f$j \in [lo, hi)\f$, \f$1 \le lo\f$, \f$hi \le N\f$ (eq. (3) on the Hertz fast
/// path, update() otherwise), with \p Monitor also their repulsive stiffness.
template <bool Monitor, class S>
void particle_contact_forces(const ChainModel<S>& md, ChainState<S>& st, std::size_t lo, std::size_t hi)
{
    const ContactLaw<S>& pp = md.pp;
    if (hertz_fast_path(md)) {
        const S c = pp.hertz_c;
        const S two_E = S(2) * pp.p.E_star, R0 = pp.p.R0;
        S* __restrict f = st.f.data();
        const S* __restrict u = st.u.data();
        for (std::size_t j = lo; j < hi; ++j) {
            const S h = u[j - 1] - u[j];
            const S hp = h > S(0) ? h : S(0);
            f[j] = detail::hertz_force_c(c, hp);
            if constexpr (Monitor) st.k_rep[j] = two_E * sqrt_rn(R0 * hp);  // hertz::stiffness
        }
    } else {
        // update() in three passes over blocks of contacts (general_law_block): the branches, labels and
        // h0 one contact at a time (update_deferred); then the square roots, divisions and arctangents of
        // the block's plastic contacts and of its contacts on eq. (15) (most contacts of a compacted chain)
        // in two loops without branches, which vectorise for double (plastic_values, unloading_values);
        // then the scatter, and the few that opened or take the series (unloading_fixup). The same
        // operations on the same values as update(), so the same bits (tests/chain/test_chain_kernel.cpp).
        // Only where it vectorises. Long double, float128 and mp50 call update() per contact, the same
        // pieces for one contact and the same bits (tested for float128 both ways). For them the blocks
        // made no measurable difference (the time is in their arithmetic): 0.90-0.97x for long double,
        // 0.94-1.00x for float128, 1.01-1.07x for mp50, in two sets of 5 interleaved runs of 2e4 paper steps.
        if constexpr (std::is_same_v<S, double>) {
            if (pp.p.adhesion) general_law_block<Monitor, true>(pp, st, lo, hi);
            else general_law_block<Monitor, false>(pp, st, lo, hi);
        } else {
            for (std::size_t j = lo; j < hi; ++j)
                st.f[j] = update<Monitor>(pp, st.hist[j], st.u[j - 1] - st.u[j], &st.k_rep[j]);
        }
    }
}

/// Force of the tool contact (contact 0) and the hammer's net force: hydraulic force minus it.
template <bool Monitor, class S> void tool_force(const ChainModel<S>& md, ChainState<S>& st)
{
    st.f[0] = md.hammer ? update<Monitor>(md.tool, st.hist[0], st.uH - st.u[0], &st.k_rep[0]) : S(0);
    st.FH = (st.hydraulic_on ? md.P : S(0)) - st.f[0];
}

/// Force of the wall contact (contact N).
template <bool Monitor, class S> void wall_force(const ChainModel<S>& md, ChainState<S>& st)
{
    const std::size_t n = static_cast<std::size_t>(md.n);
    st.f[n] = md.wall ? update<Monitor>(md.wall_law, st.hist[n], st.u[n - 1], &st.k_rep[n]) : S(0);
}

/// Net forces \f$\bar F_i = f_i - f_{i+1}\f$ of the particles \f$i \in [lo, hi)\f$.
template <class S> void net_forces(ChainState<S>& st, std::size_t lo, std::size_t hi)
{
    S* __restrict F = st.F.data();
    const S* __restrict f = st.f.data();
    for (std::size_t i = lo; i < hi; ++i) F[i] = f[i] - f[i + 1];
}
} // namespace detail

/// Contact forces at the current displacements, then the net forces. With \p Monitor, also the
/// repulsive stiffness of every contact.
template <bool Monitor, class S> void compute_forces(const ChainModel<S>& md, ChainState<S>& st)
{
    const std::size_t n = static_cast<std::size_t>(md.n);
    detail::particle_contact_forces<Monitor>(md, st, 1, n);
    detail::tool_force<Monitor>(md, st);
    detail::wall_force<Monitor>(md, st);
    detail::net_forces(st, 0, n);
}

/// Initial state: every body at rest at zero displacement with the given velocities, forces evaluated.
template <class S> ChainState<S> initial_state(const ChainModel<S>& md, const S& v_hammer, const S& v_first)
{
    ChainState<S> st;
    const std::size_t n = static_cast<std::size_t>(md.n);
    st.u.assign(n, S(0));
    st.v.assign(n, S(0));
    st.F.assign(n, S(0));
    st.hist.assign(n + 1, ContactHistory<S>{});
    st.f.assign(n + 1, S(0));
    st.k_rep.assign(n + 1, S(0));
    st.v[0] = v_first;
    st.vH = md.hammer ? v_hammer : S(0);
    st.hydraulic_on = md.hammer && md.hydraulic != HydraulicMode::never;
    compute_forces<true>(md, st);
    return st;
}

/// One step of the central-difference scheme, eqs. (17)-(18), in velocity-Verlet form:
/// \f[ v_i^{(t+\Delta t/2)} = v_i^{(t)} + \frac{\bar F_i^{(t)}}{m_i}\frac{\Delta t}{2}, \qquad
///     x_i^{(t+\Delta t)} = x_i^{(t)} + v_i^{(t+\Delta t/2)}\,\Delta t \quad (18), \qquad
///     v_i^{(t+\Delta t)} = v_i^{(t+\Delta t/2)} + \frac{\bar F_i^{(t+\Delta t)}}{m_i}\frac{\Delta t}{2} \quad (17) \f]
/// \p probe(st) is called twice with the half-step velocities in st.v: after the drift with the old
/// forces in st.F, and after the force evaluation with the new ones (the discrete energy identity needs
/// both); pass a no-op lambda otherwise, and it compiles away.
template <bool Monitor, class S, class Probe> void verlet_step(const ChainModel<S>& md, ChainState<S>& st, Probe&& probe)
{
    const std::size_t n = static_cast<std::size_t>(md.n);
    const S half_dt = md.dt / S(2);
    const S kick = half_dt / md.m;
    for (std::size_t i = 0; i < n; ++i) {
        st.v[i] += st.F[i] * kick;
        st.u[i] += st.v[i] * md.dt;
    }
    if (md.hammer) {
        st.vH += st.FH * half_dt / md.M;
        st.uH += st.vH * md.dt;
    }
    probe(st);
    compute_forces<Monitor>(md, st);
    probe(st);
    for (std::size_t i = 0; i < n; ++i) st.v[i] += st.F[i] * kick;
    if (md.hammer) st.vH += st.FH * half_dt / md.M;
    ++st.step;
}

/// Tiling of advance(): \p width particles per tile and \p steps time steps per sweep
/// (width > 2 steps); the defaults keep a tile of the Hertz chain (4 arrays of 8 bytes) in L2.
struct AdvanceTiling {
    std::size_t width = 4096;
    long long steps = 32;
};

/// \p steps steps of verlet_step() without monitor or probe, with the same arithmetic in the same order
/// for every particle and contact, so the state after it is bitwise that of \p steps calls of
/// verlet_step<false>() (tested). Two rearrangements make it faster, neither changes an operation:
/// - the closing half kick (17) of one step and the opening half kick of the next are done in one loop
///   (as two separate additions, \f$v \leftarrow (v + \bar F\,\Delta t/2m) + \bar F\,\Delta t/2m\f$);
/// - time skewing: step \f$t\f$ of a sweep runs on particles \f$[p - 2t, p + w - 2t)\f$ of tile \f$p\f$. Step \f$t\f$ at
///   particle \f$i\f$ reads \f$\bar F_i\f$ of step \f$t-1\f$, which step \f$t-1\f$ has finished once it has passed
///   \f$i + 1\f$, and \f$u_{i-1}\f$, \f$f_{i-1}\f$ of its own step, which step \f$t+1\f$ overwrites only after passing
///   \f$i - 1\f$. A lag of 1 per step would meet both; 2 leaves a margin (tests/chain/test_chain_advance.cpp
///   fails without the lag). A sweep of \p tiling.steps steps then streams the chain through memory once, not once per
///   step, which keeps the throughput per particle flat up to \f$N = 10^6\f$.
/// The caller makes no change to the state between the steps (shockchain run switches the hydraulic
/// force and samples diagnostics per step, so it uses verlet_step()).
template <class S> void advance(const ChainModel<S>& md, ChainState<S>& st, long long steps, AdvanceTiling tiling = {})
{
    if (steps <= 0) return;
    if (tiling.width <= static_cast<std::size_t>(2 * tiling.steps))
        throw std::invalid_argument("advance: the tile width must exceed twice the steps per sweep");
    const std::size_t n = static_cast<std::size_t>(md.n);
    const S half_dt = md.dt / S(2);
    const S kick = half_dt / md.m;
    // One step on particles [lo, hi): kicks and drift, the forces the new positions complete, and the
    // net forces whose two contacts are both known (F_i needs f_{i+1}: contact hi is done by the next tile).
    const auto sweep_part = [&](std::size_t lo, std::size_t hi, bool first) {
        if (lo == 0 && md.hammer) {
            if (!first) st.vH += st.FH * half_dt / md.M;
            st.vH += st.FH * half_dt / md.M;
            st.uH += st.vH * md.dt;
        }
        S* __restrict u = st.u.data();
        S* __restrict v = st.v.data();
        const S* __restrict F = st.F.data();
        if (first) {
            for (std::size_t i = lo; i < hi; ++i) {
                v[i] += F[i] * kick;
                u[i] += v[i] * md.dt;
            }
        } else {
            for (std::size_t i = lo; i < hi; ++i) {
                S vi = v[i] + F[i] * kick;
                vi += F[i] * kick;
                v[i] = vi;
                u[i] += vi * md.dt;
            }
        }
        detail::particle_contact_forces<false>(md, st, std::max<std::size_t>(lo, 1), hi);
        if (lo == 0) detail::tool_force<false>(md, st);
        if (hi == n) detail::wall_force<false>(md, st);
        detail::net_forces(st, lo == 0 ? 0 : lo - 1, hi == n ? n : hi - 1);
    };
    const std::size_t w = tiling.width;
    for (long long k0 = 0; k0 < steps; k0 += tiling.steps) {
        const long long nt = std::min(tiling.steps, steps - k0);
        const std::size_t reach = n + static_cast<std::size_t>(2 * (nt - 1));  // the last step's window must pass n
        for (std::size_t p = 0; p < reach; p += w) {
            for (long long t = 0; t < nt; ++t) {
                const std::size_t lag = static_cast<std::size_t>(2 * t);
                const std::size_t lo = p > lag ? p - lag : 0;
                const std::size_t hi = std::min(n, p + w > lag ? p + w - lag : 0);
                if (lo < hi) sweep_part(lo, hi, k0 + t == 0);
            }
        }
    }
    for (std::size_t i = 0; i < n; ++i) st.v[i] += st.F[i] * kick;
    if (md.hammer) st.vH += st.FH * half_dt / md.M;
    st.step += steps;
}

} // namespace shockchain
