#pragma once
/// \file
/// A scene run: the chain of chain.hpp integrated to the end time, with the diagnostics of section 4.1
/// of \cite shoaib2011 (shock front, passage time, kinetic energies), the energy ledger, the discrete
/// energy identity of the scheme and the stability monitor. No I/O: frames go to a callback.

#include "shockchain/chain.hpp"
#include "shockchain/errors.hpp"
#include "shockchain/io.hpp"
#include "shockchain/scene_law.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <optional>
#include <vector>

namespace shockchain {

/// Everything a run needs beyond the chain itself.
template <class S> struct RunSetup {
    ChainModel<S> model;
    S R;                     ///< particle radius [m]
    S v0;                    ///< hammer impact velocity [m/s]
    S v_first;               ///< initial velocity of particle 1 [m/s]
    S end_time;              ///< [s]
    long long steps;         ///< number of steps
    long long out_every;     ///< steps between frames
    int end_margin;          ///< particles left out at each end of the front-speed fit
    S radius_limit;          ///< largest allowed contact radius / R
    double radius_warn;      ///< contact radius / R beyond which the run is flagged
    S f_t;                   ///< eq. (19) factor (NaN when the step is explicit)
    S dt_eq19;               ///< eq. (19) step with the scene's f_t [s]
    bool dt_explicit;
    S powder_mass;           ///< N m [kg]
    S hammer_energy_J_per_g; ///< hammer KE per gram of powder
};

inline HydraulicMode parse_hydraulic(const std::string& s)
{
    if (s == "until_stop") return HydraulicMode::until_stop;
    if (s == "never") return HydraulicMode::never;
    return HydraulicMode::always;
}

/// Resolve a scene into a RunSetup; InputError for inconsistent keys.
template <class S> RunSetup<S> make_setup(const Scene& sc)
{
    RunSetup<S> r;
    auto& md = r.model;
    md.n = static_cast<int>(sc.integer("chain.count"));
    r.R = sc.real<S>("chain.diameter_m") / S(2);
    const Material<S> part = particle_material<S>(sc);
    md.m = sphere_mass(r.R, part.density_kg_per_m3);
    md.hammer = sc.boolean("hammer.enabled");
    md.wall = sc.boolean("wall.enabled");
    md.pp = scene_law<S>(sc, PairType::particle_particle);
    md.tool = scene_law<S>(sc, PairType::tool_particle);
    md.wall_law = scene_law<S>(sc, PairType::wall_particle);
    r.v0 = sc.real<S>("hammer.velocity_m_per_s");
    r.v_first = sc.real<S>("chain.first_velocity_m_per_s");
    r.powder_mass = S(md.n) * md.m;
    const bool has_mass = sc.has("hammer.mass_kg"), has_energy = sc.has("hammer.energy_J_per_g");
    if (md.hammer) {
        if (has_mass == has_energy)
            throw InputError(std::string("scene keys 'hammer.mass_kg' and 'hammer.energy_J_per_g': give exactly one (") +
                             (has_mass ? "both are set" : "neither is set") + ")");
        const S grams = r.powder_mass * S(1000);
        if (has_mass) {
            md.M = sc.real<S>("hammer.mass_kg");
            r.hammer_energy_J_per_g = md.M * r.v0 * r.v0 / S(2) / grams;
        } else {
            r.hammer_energy_J_per_g = sc.real<S>("hammer.energy_J_per_g");
            md.M = S(2) * r.hammer_energy_J_per_g * grams / (r.v0 * r.v0);
        }
    } else {
        md.M = S(0);
        r.hammer_energy_J_per_g = S(0);
    }
    md.P = sc.real<S>("hydraulic.pressure_Pa") * pi<S>() * r.R * r.R;  // A: tool diameter = particle diameter
    md.hydraulic = parse_hydraulic(sc.text("hydraulic.mode"));
    r.f_t = sc.real<S>("time.f_t");
    r.dt_eq19 = dt_eq19(r.f_t, md.m, md.pp.k);  // k of eq. (10), particle-particle
    r.dt_explicit = sc.has("time.dt_s");
    md.dt = r.dt_explicit ? sc.real<S>("time.dt_s") : r.dt_eq19;
    r.end_time = sc.real<S>("time.end_s");
    if (!(r.end_time > md.dt))
        throw InputError("scene key 'time.end_s' = " + sc.text("time.end_s") + ": must exceed the time step " +
                         fmt(md.dt, 6) + " s");
    using std::ceil;
    using std::llround;
    r.steps = static_cast<long long>(llround(r.end_time / md.dt));
    const S interval = sc.real<S>("output.interval_s");
    r.out_every = std::max<long long>(1, static_cast<long long>(llround(interval / md.dt)));
    r.end_margin = static_cast<int>(sc.integer("diagnostics.end_margin"));
    if (!sc.is_explicit("diagnostics.end_margin")) r.end_margin = std::min(r.end_margin, std::max(0, (md.n - 3) / 2));
    if (2 * r.end_margin + 3 > md.n && sc.is_explicit("diagnostics.end_margin"))
        throw InputError("scene key 'diagnostics.end_margin' = " + sc.text("diagnostics.end_margin") +
                         ": leaves fewer than 3 particles to fit with chain.count = " + std::to_string(md.n) +
                         "; valid range 1 .. " + std::to_string((md.n - 3) / 2));
    r.radius_limit = sc.real<S>("limits.max_radius_ratio");
    r.radius_warn = sc.real_double("limits.warn_radius_ratio");
    // Eq. (11): fully elastic unloading needs chi < 1 for every adhesive contact type of the chain.
    for (const auto& [law, active, name] : {std::tuple{&md.pp, true, "particle-particle"},
                                            std::tuple{&md.tool, md.hammer, "tool-particle"},
                                            std::tuple{&md.wall_law, md.wall, "wall-particle"}}) {
        if (!active || !law->p.adhesion || law->p.model != ContactModel::elastoplastic) continue;
        const S chi = chi_max(*law);
        if (!(chi < S(1)))
            throw InputError(std::string("the scene's parameters give chi = ") + fmt(chi, 6) + " >= 1 (eq. (11)) for " +
                             name + " contacts at the yield overlap: fully elastic unloading does not hold; "
                             "valid range chi < 1 (lower adhesion.work_J_per_m2 or raise particle.yield_stress_Pa)");
    }
    return r;
}

/// Energy ledger of one instant [J].
template <class S> struct Ledger {
    S ke_particles, ke_hammer, hydraulic_work, elastic, adhesion_work, dissipation, residual, input;
};

/// Results of a run, for summary.json (double: these are reported numbers, not state).
struct RunSummary {
    double time_step_s = 0, dt_eq19_s = 0, f_t = 0, end_time_s = 0;
    bool dt_explicit = false;
    long long steps = 0;
    double wall_time_s = 0;
    double particle_mass_kg = 0, hammer_mass_kg = 0, hammer_energy_J_per_g = 0, hammer_ke0_J = 0;
    double hydraulic_force_N = 0, plastic_stiffness_N_per_m = 0, yield_overlap_m = 0;
    std::vector<double> front_speed_m_per_s;
    double front_passage_time_s = NAN, front_passage_time_full_s = NAN;
    int dead_end_particle = 0;
    double ke_ratio_at_dead_end = NAN, ke_ratio_at_dead_end_vs_initial = NAN, time_shock_at_dead_end_s = NAN;
    double ke_ratio_max_first_cycle = NAN;
    double hammer_stop_time_s = NAN;
    double shock_cycles_until_stop = NAN;
    int half_cycles_until_stop = 0;
    double max_compaction_m = 0, max_contact_force_N = 0;
    double energy_balance_max_rel = 0, energy_balance_end_rel = 0;
    double verlet_identity_rel = 0;
    double stability_margin_min = INFINITY;
    double max_radius_ratio = 0, max_overlap_ratio = 0;
    bool radius_warning = false;
    double contact_steps_per_s = 0;
    int contacts = 0;
    double chi_max = NAN;
    double yield_force_jump_N = 0;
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

/// Called at every frame (t = 0 and every out_every steps).
template <class S> using FrameSink = std::function<void(const ChainModel<S>&, const ChainState<S>&, const Ledger<S>&, int front, double margin)>;

/// Called now and then with the fraction done.
using Progress = std::function<void(double)>;

/// Integrate a scene. Throws NumericalError (non-finite state, stability limit, validity limit).
template <class S>
RunSummary simulate(const RunSetup<S>& r, const FrameSink<S>& sink, const std::atomic<bool>* interrupted,
                    const Progress& progress)
{
    const auto& md = r.model;
    const std::size_t n = static_cast<std::size_t>(md.n);
    const double dt_d = to_double(md.dt);
    RunSummary out;
    out.time_step_s = dt_d;
    out.dt_eq19_s = to_double(r.dt_eq19);
    out.f_t = r.dt_explicit ? to_double(md.dt / r.dt_eq19 * r.f_t) : to_double(r.f_t);
    out.dt_explicit = r.dt_explicit;
    out.end_time_s = to_double(r.end_time);
    out.steps = r.steps;
    out.particle_mass_kg = to_double(md.m);
    out.hammer_mass_kg = to_double(md.M);
    out.hammer_energy_J_per_g = to_double(r.hammer_energy_J_per_g);
    out.hydraulic_force_N = md.hammer && md.hydraulic != HydraulicMode::never ? to_double(md.P) : 0.0;
    out.plastic_stiffness_N_per_m = to_double(md.pp.k);
    out.yield_overlap_m = to_double(md.pp.h_y);
    out.contacts = md.n - 1 + (md.hammer ? 1 : 0) + (md.wall ? 1 : 0);
    out.chi_max = md.pp.p.adhesion ? to_double(chi_max(md.pp)) : NAN;
    out.yield_force_jump_N = to_double(yield_force_jump(md.pp));

    ChainState<S> st = initial_state(md, r.v0, r.v_first);
    const auto [kep0, keh0] = kinetic_energies(md, st);
    const S ke0 = kep0 + keh0;
    out.hammer_ke0_J = to_double(keh0);
    S w_hyd = S(0);

    // Discrete energy identity of velocity Verlet (see docs/theory.md, "Energy"): with
    // Q = KE - sum_b dt^2/(8 m_b) F_b^2, Q_{n+1} - Q_n = sum_b (F_b^n + F_b^{n+1})/2 * dx_b exactly.
    const S half_dt = md.dt / S(2);
    const auto shadow = [&](const ChainState<S>& s) {
        S q = S(0);
        for (std::size_t i = 0; i < n; ++i) q += s.F[i] * s.F[i];
        q *= md.dt * md.dt / (S(8) * md.m);
        if (md.hammer) q += md.dt * md.dt / (S(8) * md.M) * s.FH * s.FH;
        const auto [a, b] = kinetic_energies(md, s);
        return a + b - q;
    };
    const S q0 = shadow(st);
    S w_trap = S(0), w_trap_abs = S(0);
    const auto probe = [&](const ChainState<S>& s) {
        S acc = S(0);
        for (std::size_t i = 0; i < n; ++i) acc += s.F[i] * s.v[i];
        if (md.hammer) acc += s.FH * s.vH;
        acc *= half_dt;  // (F/2) * v_half * dt, the trapezoid work of this half of the step
        w_trap += acc;
        using std::abs;
        w_trap_abs += abs(acc);
    };

    FrontTracker ft(md.n, r.end_margin, to_double(S(2) * r.R));
    const std::size_t mid = n / 2;
    std::vector<double> mid_force;
    bool stopped = false;
    double vH_prev = to_double(st.vH);
    double ke_ratio_max = 0;
    double energy_max_rel = 0;
    const double e_scale = std::max(1e-300, to_double(ke0));

    const auto front_of = [&](const ChainState<S>& s) {
        std::size_t best = 0;
        S bv = S(-1);
        using std::abs;
        for (std::size_t i = 0; i < n; ++i) {
            const S a = abs(s.F[i]);
            if (a > bv) bv = a, best = i;
        }
        return static_cast<int>(best);
    };
    const auto check_validity = [&](const ChainState<S>& s, double t) {
        for (int j = 0; j <= md.n; ++j) {
            if (!contact_active(md, j)) continue;
            const auto& c = s.hist[static_cast<std::size_t>(j)];
            const S a = contact_radius(law_of(md, j), c, overlap(md, s, j));
            const S amax = c.yielded ? std::max(a, c.a0) : a;
            const double ratio = to_double(amax / r.R);
            out.max_radius_ratio = std::max(out.max_radius_ratio, ratio);
            const double hr = to_double((c.yielded ? c.h0 : overlap(md, s, j)) / r.R);
            out.max_overlap_ratio = std::max(out.max_overlap_ratio, hr);
            if (!(amax <= r.radius_limit * r.R))
                throw NumericalError("validity limit exceeded at step " + std::to_string(s.step) + ", t = " +
                                     fmt(t, 6) + " s: contact " + std::to_string(j) + " (" +
                                     std::string(regime_name(c.regime)) + ") has contact radius a = " + fmt(amax, 6) +
                                     " m = " + fmt(ratio, 4) + " R > limits.max_radius_ratio = " +
                                     fmt(r.radius_limit, 4) + " (small-strain contact theory, docs/ambiguities.md A7)");
        }
    };
    const auto stability = [&](const ChainState<S>& s, double t) {
        // Gershgorin bound per body (timestep_eq19.hpp): lambda_i = 2 (k_i + k_{i+1}) / m.
        S kmax = S(0);
        std::size_t at = 0;
        for (std::size_t i = 0; i < n; ++i) {
            const S k = s.k_rep[i] + s.k_rep[i + 1];
            if (k > kmax) kmax = k, at = i;
        }
        S lam = gershgorin_lambda(kmax, md.m);
        if (md.hammer) lam = std::max(lam, gershgorin_lambda(s.k_rep[0], md.M));
        if (lam == S(0)) return;
        const S dt_crit = S(2) / sqrt_rn(lam);
        const double margin = to_double(dt_crit / md.dt);
        out.stability_margin_min = std::min(out.stability_margin_min, margin);
        if (!(margin >= 1.0)) {
            const std::size_t j = s.k_rep[at] >= s.k_rep[at + 1] ? at : at + 1;
            throw NumericalError("stability limit exceeded at step " + std::to_string(s.step) + ", t = " + fmt(t, 6) +
                                 " s: contact " + std::to_string(j) + " (" +
                                 std::string(regime_name(s.hist[j].regime)) + ") stiffness " + fmt(s.k_rep[j], 6) +
                                 " N/m; particle " + std::to_string(at + 1) + " limit dt_crit = " + fmt(dt_crit, 6) +
                                 " s < dt = " + fmt(md.dt, 6) + " s (margin " + fmt(margin, 4) +
                                 "); lower time.f_t or time.dt_s");
        }
    };
    const auto frame = [&](const ChainState<S>& s, int front, double margin) {
        const Ledger<S> L = ledger(md, s, ke0, w_hyd);
        energy_max_rel = std::max(energy_max_rel, std::abs(to_double(L.residual)) / e_scale);
        if (sink) sink(md, s, L, front, margin);
    };

    refresh_regimes(md, st);
    check_validity(st, 0.0);
    frame(st, 0, INFINITY);
    const auto t0 = std::chrono::steady_clock::now();
    auto last_progress = t0;
    for (long long k = 1; k <= r.steps; ++k) {
        verlet_step<true>(md, st, probe);
        const double t = dt_d * static_cast<double>(k);
        // Non-finite state: any NaN/Inf force propagates into the sum.
        S fs = st.FH;
        for (std::size_t i = 0; i < n; ++i) fs += st.F[i];
        if (!is_finite(fs) || !is_finite(st.uH) || !is_finite(st.vH)) {
            std::size_t bad = 0;
            while (bad < n && is_finite(st.F[bad])) ++bad;
            throw NumericalError("non-finite state at step " + std::to_string(k) + ", t = " + fmt(t, 6) +
                                 " s: particle " + std::to_string(bad + 1) + " net force " +
                                 (bad < n ? fmt(st.F[bad], 6) : std::string("finite")) + ", hammer v = " +
                                 fmt(st.vH, 6));
        }
        stability(st, t);
        for (std::size_t j = 0; j <= n; ++j) out.max_contact_force_N = std::max(out.max_contact_force_N, to_double(st.f[j]));
        out.max_compaction_m = std::max(out.max_compaction_m, to_double(st.uH));

        // Hammer stop: first zero crossing of its velocity, interpolated linearly within the step.
        const double vH = to_double(st.vH);
        if (md.hammer && !stopped && vH <= 0) {
            stopped = true;
            out.hammer_stop_time_s = t - dt_d * vH / (vH - vH_prev);
            out.half_cycles_until_stop = ft.half_cycles;
            if (md.hydraulic == HydraulicMode::until_stop && st.hydraulic_on) {
                w_hyd = md.P * st.uH;
                st.hydraulic_on = false;
                const S fh_old = st.FH;
                st.FH = -st.f[0];  // the force is removed from this instant on
                // Q jumps by -dt^2/(8M) (FH_new^2 - FH_old^2) with no work done: book it.
                w_trap -= md.dt * md.dt / (S(8) * md.M) * (st.FH * st.FH - fh_old * fh_old);
            }
        }
        vH_prev = vH;
        if (st.hydraulic_on) w_hyd = md.P * st.uH;

        const int front = front_of(st);
        if (!stopped || !md.hammer) {
            if (ft.half_cycles == 0) mid_force.push_back(to_double(st.F[mid]));
            // "When the shock hits the dead end": the front at its farthest in the first half cycle.
            if (ft.feed(front, t) == FrontTracker::Event::new_extreme && ft.half_cycles == 0) {
                const auto [kp, kh] = kinetic_energies(md, st);
                out.ke_ratio_at_dead_end = kh > S(0) ? to_double(kp / kh) : NAN;
                out.ke_ratio_at_dead_end_vs_initial = to_double(kp / keh0);
                out.time_shock_at_dead_end_s = t;
                out.dead_end_particle = front + 1;
            }
        }
        if (ft.half_cycles < 2 && md.hammer) {
            const auto [kp, kh] = kinetic_energies(md, st);
            if (kh > S(0)) ke_ratio_max = std::max(ke_ratio_max, to_double(kp / kh));
        }
        if (k % r.out_every == 0 || k == r.steps) {
            refresh_regimes(md, st);
            check_validity(st, t);
            frame(st, front, out.stability_margin_min);
        }
        if ((k & 4095) == 0) {
            if (interrupted && interrupted->load()) throw IoError("interrupted by a signal; no output written");
            const auto now = std::chrono::steady_clock::now();
            if (progress && now - last_progress > std::chrono::milliseconds(200)) {
                progress(static_cast<double>(k) / static_cast<double>(r.steps));
                last_progress = now;
            }
        }
    }
    const auto t1 = std::chrono::steady_clock::now();
    out.wall_time_s = std::chrono::duration<double>(t1 - t0).count();
    out.contact_steps_per_s = static_cast<double>(out.contacts) * static_cast<double>(r.steps) / out.wall_time_s;
    out.front_speed_m_per_s = ft.speeds;
    if (ft.half_cycles == 0) {  // the front never turned at the dead end: no dead-end values
        out.ke_ratio_at_dead_end = out.ke_ratio_at_dead_end_vs_initial = out.time_shock_at_dead_end_s = NAN;
        out.dead_end_particle = 0;
    }
    out.front_passage_time_s = pulse_fwhm(mid_force, dt_d);
    out.front_passage_time_full_s = pulse_duration(mid_force, dt_d);
    out.ke_ratio_max_first_cycle = md.hammer ? ke_ratio_max : NAN;
    out.radius_warning = out.max_radius_ratio > r.radius_warn;
    // Cycles until the stop: the stop time over the cycle period measured from the half-cycle end times
    // (their detection lag cancels in the differences). Counting completed half cycles instead flips by
    // 1/2 when the stop falls as the front returns to an end (the turn is detected a few particles late).
    if (stopped && ft.ends.size() >= 2)
        out.shock_cycles_until_stop = out.hammer_stop_time_s /
                                      (2 * (ft.ends.back() - ft.ends.front()) / static_cast<double>(ft.ends.size() - 1));
    if (!stopped) out.half_cycles_until_stop = ft.half_cycles;
    const Ledger<S> Lend = ledger(md, st, ke0, w_hyd);
    out.energy_balance_end_rel = std::abs(to_double(Lend.residual)) / e_scale;
    out.energy_balance_max_rel = std::max(energy_max_rel, out.energy_balance_end_rel);
    using std::abs;
    const S ident = (shadow(st) - q0) - w_trap;
    out.verlet_identity_rel = to_double(abs(ident) / std::max(w_trap_abs, abs(q0) + eps<S>()));
    return out;
}

} // namespace shockchain
