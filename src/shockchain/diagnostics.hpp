#pragma once
/// \file
/// The diagnostics of a run, as functions of the chain's state: the shock-front tracker and the pulse
/// measures of section 4.1 of \cite shoaib2011, the kinetic energies and the energy ledger.

#include "shockchain/chain.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>
#include <vector>

namespace shockchain {

/// Energy ledger of one instant [J].
template <class S> struct Ledger {
    S ke_particles, ke_hammer, hydraulic_work, elastic, adhesion_work, dissipation, residual, input;
};

/// Least-squares slope of y against x.
inline double ls_slope(const std::vector<double>& x, const std::vector<double>& y)
{
    const double n = static_cast<double>(x.size());
    double sx = 0, sy = 0;
    for (std::size_t i = 0; i < x.size(); ++i) sx += x[i], sy += y[i];
    const double mx = sx / n, my = sy / n;
    double sxy = 0, sxx = 0;
    for (std::size_t i = 0; i < x.size(); ++i) sxy += (x[i] - mx) * (y[i] - my), sxx += (x[i] - mx) * (x[i] - mx);
    return sxx > 0 ? sxy / sxx : NAN;
}

/// Shock-front tracker (paper section 4.1): the front is the particle with the largest absolute net
/// force. A half cycle runs from one chain end to the other: it ends when the front, having come within
/// `margin` particles of the far end, falls back by `margin/2` particles (the front turns a few
/// particles short of the end, where the reflection forms). Its speed is the least-squares slope of
/// the front's position against the time it first reached each particle, the `margin` particles
/// nearest either end left out. A front sample more than `max_jump` particles from the last accepted
/// one is ringing elsewhere in the chain, not the front (the front moves about one particle per
/// d/c ~ 0.13 us, i.e. ~100 steps at f_t = 0.01): it is ignored unless it persists for `relock` steps.
struct FrontTracker {
    static constexpr int max_jump = 3;
    static constexpr int relock = 200;
    int last = 0, rejects = 0;
    enum class Event { none, new_extreme, ended };
    int n, margin, turn;
    double d;                 // particle diameter [m]
    int dir = +1;             // +1 towards the dead end
    int half_cycles = 0;
    int extreme = 0;          // farthest particle reached in this half cycle
    std::vector<double> first_arrival;  // per particle, this half cycle; NaN until reached
    std::vector<double> speeds;
    std::vector<double> ends;  // times at which half cycles ended (turn detected)
    FrontTracker(int n_, int margin_, double d_)
        : n(n_), margin(margin_), turn(std::max(2, margin_ / 2)), d(d_), first_arrival(static_cast<std::size_t>(n_), NAN)
    {
    }

    Event feed(int front, double t)
    {
        if (std::abs(front - last) > max_jump && ++rejects <= relock) return Event::none;
        rejects = 0;
        last = front;
        auto& fa = first_arrival[static_cast<std::size_t>(front)];
        if (std::isnan(fa)) fa = t;
        Event ev = Event::none;
        if ((dir > 0 && front > extreme) || (dir < 0 && front < extreme)) {
            extreme = front;
            ev = Event::new_extreme;
        }
        const bool near_end = dir > 0 ? extreme >= n - 1 - margin : extreme <= margin;
        const bool turned = dir > 0 ? front <= extreme - turn : front >= extreme + turn;
        if (!(near_end && turned)) return ev;
        std::vector<double> ts, xs;
        for (int i = margin; i < n - margin; ++i) {
            const double ta = first_arrival[static_cast<std::size_t>(i)];
            if (!std::isnan(ta)) ts.push_back(ta), xs.push_back(d * i);
        }
        speeds.push_back(xs.size() >= 3 ? std::abs(ls_slope(ts, xs)) : NAN);
        ends.push_back(t);
        ++half_cycles;
        dir = -dir;
        extreme = front;
        std::fill(first_arrival.begin(), first_arrival.end(), NAN);
        first_arrival[static_cast<std::size_t>(front)] = t;
        return Event::ended;
    }
};

/// Duration of the first positive pulse of \p f sampled every \p dt from t = 0: from its first rise
/// above 1 % of the peak to its first fall to zero after the peak.
inline double pulse_duration(const std::vector<double>& f, double dt)
{
    if (f.empty()) return NAN;
    const auto pk = std::max_element(f.begin(), f.end());
    if (*pk <= 0) return NAN;
    std::size_t i = 0;
    while (f[i] < 0.01 * *pk) ++i;
    std::size_t j = static_cast<std::size_t>(pk - f.begin());
    while (j < f.size() && f[j] > 0) ++j;
    if (j >= f.size()) return NAN;
    return dt * static_cast<double>(j - i);
}

/// Full width at half maximum of the first positive pulse of \p f sampled every \p dt from t = 0.
inline double pulse_fwhm(const std::vector<double>& f, double dt)
{
    if (f.empty()) return NAN;
    const auto pk = std::max_element(f.begin(), f.end());
    if (*pk <= 0) return NAN;
    const double half = *pk / 2;
    const std::size_t ip = static_cast<std::size_t>(pk - f.begin());
    std::size_t i = 0;
    while (i < ip && f[i] < half) ++i;
    if (i == 0) return NAN;
    const double t_up = dt * ((double)i - 1 + (half - f[i - 1]) / (f[i] - f[i - 1]));
    std::size_t j = ip;
    while (j < f.size() && f[j] >= half) ++j;
    if (j >= f.size()) return NAN;
    const double t_dn = dt * ((double)j - 1 + (f[j - 1] - half) / (f[j - 1] - f[j]));
    return t_dn - t_up;
}

/// Kinetic energy of the particles and of the hammer.
template <class S> std::pair<S, S> kinetic_energies(const ChainModel<S>& md, const ChainState<S>& st)
{
    S ke = S(0);
    for (const S& v : st.v) ke += v * v;
    ke *= md.m / S(2);
    return {ke, md.hammer ? md.M * st.vH * st.vH / S(2) : S(0)};
}

/// Energy ledger: initial KE + hydraulic work = particle KE + hammer KE + recoverable elastic energy
/// + plastic dissipation + adhesion work (+ residual). Contact work terms are the closed-form path
/// integrals of regime.hpp, so the residual is the integration error of the scheme alone.
template <class S> Ledger<S> ledger(const ChainModel<S>& md, const ChainState<S>& st, const S& ke0, const S& w_hyd)
{
    Ledger<S> L{};
    std::tie(L.ke_particles, L.ke_hammer) = kinetic_energies(md, st);
    L.hydraulic_work = w_hyd;
    L.elastic = L.adhesion_work = L.dissipation = S(0);
    for (int j = 0; j <= md.n; ++j) {
        if (!contact_active(md, j)) continue;
        const auto& c = st.hist[static_cast<std::size_t>(j)];
        if (c.regime == Regime::separated && !c.yielded) continue;
        const ContactEnergy<S> e = energy(law_of(md, j), c, overlap(md, st, j));
        L.elastic += e.recoverable_rep;
        L.dissipation += e.work_rep - e.recoverable_rep;
        L.adhesion_work += e.work_adh;
    }
    L.input = ke0 + w_hyd;
    L.residual = L.input - (L.ke_particles + L.ke_hammer + L.elastic + L.dissipation + L.adhesion_work);
    return L;
}

} // namespace shockchain
