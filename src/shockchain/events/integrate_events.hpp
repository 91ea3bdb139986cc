#pragma once
/// \file
/// Converged solutions of the hybrid chain (hybrid_chain.hpp): an adaptive explicit Runge-Kutta method
/// of high order between regime switches, every switch located as the root of its switching function
/// and the mode changed exactly there (docs/events.md).
///
/// - Between switches the right-hand side is smooth, so the embedded pair integrates at its own order;
///   a step that ends with a guard violated is cut back to the earliest root of the violated guards,
///   found by Newton's method safeguarded by a bracket (regula falsi when a Newton step leaves it) on the
///   step map \f$\tau \mapsto \Phi_\tau(y_0)\f$
///   (one fixed step of the same method from the step start, of length \f$\tau\f$).
/// - The hammer stop (the first zero of its velocity) is an event too: it switches the hydraulic force
///   off when `hydraulic.mode = until_stop` and gives the exact stop time and largest compaction.
/// - Dense output for the observer is taken the same way: a fixed step from the last accepted point to
///   each sample time, so the samples do not change the steps taken.
///
/// The driver is generic over the stepper (detail::drive()): Boost.Odeint's Runge-Kutta-Fehlberg 7(8)
/// in any scalar (integrate_events()), and GSL's rk8pd in double (gsl_events.hpp), with the same
/// right-hand side, guards and event logic.

#include "shockchain/chain.hpp"
#include "shockchain/events/events_api.hpp"
#include "shockchain/events/hybrid_chain.hpp"
#include "shockchain/stability_exact.hpp"

#include <boost/numeric/odeint/stepper/controlled_runge_kutta.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_fehlberg78.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

// Odeint finds the scalar of a state by following `value_type` typedefs down to a type without one;
// Boost.Multiprecision numbers define `value_type` as themselves, so the chain does not end. The
// norm of a vector of them is the number itself.
/// \cond
namespace boost::numeric::odeint {
template <class Backend, boost::multiprecision::expression_template_option ET>
struct norm_result_type<std::vector<boost::multiprecision::number<Backend, ET>>, void> {
    using type = boost::multiprecision::number<Backend, ET>;
};
} // namespace boost::numeric::odeint
/// \endcond

namespace shockchain::events {

/// The largest repulsive tangent stiffness contact law \p law reaches on its first loading [N/m], for
/// initial_step(): elastoplastic, the larger of the Hertz stiffness \f$2E^*\sqrt{R_0h_y}\f$ at the yield
/// overlap (eq. (3)) and the plastic \f$k\f$ (eq. (10)); plastic_linear, \f$k\f$; hertz (no yield), the
/// Hertz stiffness at the largest overlap of a pair of reduced mass \p mu closing at \p V, from
/// \f$\tfrac25\tfrac43E^*\sqrt{R_0}h^{5/2} = \tfrac12\mu V^2\f$.
template <class S> S loading_stiffness(const ContactLaw<S>& law, const S& mu, const S& V)
{
    using std::pow;
    switch (law.p.model) {
    case ContactModel::plastic_linear: return law.k;
    case ContactModel::hertz: {
        const S h_max = pow(S(5) * mu * V * V / (S(4) * law.hertz_c), S(2) / S(5));
        return hertz::stiffness(law.p.E_star, law.p.R0, h_max);
    }
    case ContactModel::elastoplastic: break;
    }
    return law.h_y > S(0) ? std::max(law.k, hertz::stiffness(law.p.E_star, law.p.R0, law.h_y)) : law.k;
}

/// The first trial step of integrate_events() when EventsOptions::dt_initial is 0 [s], from the state
/// \p st at its start (\p V the largest initial speed): the smaller of two steps, each putting one known
/// leading error term at rel_tol, the step-size control's target on the scaled state (detail::Scaled:
/// displacements in units of L, velocities of V). The controller corrects it from the first estimate.
/// 1. The fastest mode of the engaged chain:
///    \f$\Delta t_{s} = (9!\,\mathrm{rel\_tol})^{1/9}/\omega_{max}\f$, \f$\omega_{max} = 2/\Delta t_{crit}\f$,
///    \f$\Delta t_{crit}\f$ the exact critical step of the linearised chain (stability_exact.hpp) with every
///    contact at its loading_stiffness() (\f$\mu = m\f$ bounds the reduced masses). The remainder of a
///    Taylor expansion of order 8 of an oscillation at \f$\omega\f$ over \f$\Delta t\f$ is at most
///    \f$(\omega\Delta t)^9/9!\f$ of its amplitude. At \f$t = 0\f$ every overlap is 0 and so is every Hertz
///    stiffness (the limit at the current state is infinite): the stiffnesses are those the contacts
///    reach once engaged. Beyond 2000 bodies (the eigenvalue problem costs \f$O(N^2)\f$) the Gershgorin
///    bound, a lower bound of \f$\Delta t_{crit}\f$, stands in.
/// 2. The touch: a contact closing at \f$\dot h_j > 0\f$ from \f$h = 0\f$ has a force that is not analytic
///    in t there (\f$F \propto t^{3/2}\f$ by eq. (3), \f$t^{3/4}\f$ with adhesion), which no Runge-Kutta
///    step represents; its whole contribution to a velocity over \f$\Delta t\f$ is at most
///    \f$\max|F|\,\Delta t/m\f$. \f$\Delta t_{e}\f$ is the longest step, by halving from \f$\Delta t_s\f$, with
///    \f$|F_j(\dot h_j\Delta t)|\,\Delta t/m \le \mathrm{rel\_tol}\,V\f$ for every contact touching and
///    closing at the start (\f$h_j = 0\f$, engaged: mode_from_history()), \f$F_j\f$ the force of its mode at
///    the overlap it reaches at constant rate, m the particle mass (the hammer is heavier).
template <class S> S initial_step(const ChainModel<S>& md, const EventsState<S>& st, const S& V, const S& rel_tol)
{
    using std::abs;
    using std::pow;
    const std::size_t n = static_cast<std::size_t>(md.n);
    std::vector<S> k(n + 1, S(0));
    for (int j = 0; j <= md.n; ++j)
        if (contact_active(md, j)) k[std::size_t(j)] = loading_stiffness(law_of(md, j), md.m, V);
    const double dt_crit = md.n <= 2000 ? critical_step_exact(md, k) : critical_step_gershgorin(md, k);
    if (!(dt_crit < INFINITY)) return sqrt_rn(md.m / md.pp.k) / S(1000);  // no contact: 10^-3 T
    S dt = S(dt_crit / 2) * pow(S(362880) * rel_tol, S(1) / S(9));
    for (int j = 0; j <= md.n; ++j) {
        if (!contact_active(md, j)) continue;
        const std::size_t jj = static_cast<std::size_t>(j);
        const S h = j == 0 ? st.uH - st.u[0] : (j == md.n ? st.u[n - 1] : st.u[jj - 1] - st.u[jj]);
        const S hdot = j == 0 ? st.vH - st.v[0] : (j == md.n ? st.v[n - 1] : st.v[jj - 1] - st.v[jj]);
        const Mode mode = st.modes[jj].mode;
        if (!(h == S(0) && hdot > S(0)) || !(mode == Mode::elastic || mode == Mode::plastic)) continue;  // a touch
        for (int it = 0; it < 200 && abs(mode_force(law_of(md, j), st.modes[jj], hdot * dt)) * dt > rel_tol * V * md.m; ++it)
            dt /= S(2);
    }
    return dt;
}

namespace detail {

/// The scaled first-order system \f$y = (u/L, u_H/L, v/V, v_H/V)\f$ with \f$T = \sqrt{m/k}\f$ (eq. (19)'s time
/// scale, \f$k\f$ of eq. (10)), \f$V\f$ the largest initial speed and \f$L = VT\f$: the error control's
/// absolute tolerance then acts on O(1) numbers (overlaps in units of \f$L\f$, about the paper scene's
/// \f$h_y\f$).
template <class S> struct Scaled {
    const ChainModel<S>* md;
    const std::vector<ContactMode<S>>* modes;
    const bool* hydraulic_on;
    long long* evals;
    void (*angles)(const S*, const S*, S*, std::size_t) = nullptr;  ///< EventsOptions::angles
    // forces() with EventsOptions::angles: the BranchPoint of each unloading contact (s, x, opened: kept in
    // separate arrays, since a struct stored field by field and read back stalls the loop on store
    // forwarding), the arguments of the angles (x, s15; (0, 1) where none is needed) and the angles.
    mutable std::vector<S> bs, bx, ax, as, ath;
    mutable std::vector<char> bopen;
    S T, V, L;
    std::size_t n;

    std::size_t dim() const { return 2 * (n + 1); }
    S h_of(const S* y, std::size_t j) const
    {
        if (j == 0) return md->hammer ? L * (y[n] - y[0]) : S(0);
        if (j == n) return md->wall ? L * y[n - 1] : S(0);
        return L * (y[j - 1] - y[j]);
    }
    /// \f$\dot h\f$ in units of V.
    S hdot_scaled(const S* y, std::size_t j) const
    {
        const S* w = y + n + 1;
        if (j == 0) return md->hammer ? w[n] - w[0] : S(0);
        if (j == n) return md->wall ? w[n - 1] : S(0);
        return w[j - 1] - w[j];
    }
    S force(const S* y, std::size_t j) const
    {
        const int jj = static_cast<int>(j);
        if (!contact_active(*md, jj)) return S(0);
        return mode_force(law_of(*md, jj), (*modes)[j], h_of(y, j));
    }
    /// Contact forces into \p f (size N+1). With EventsOptions::angles: first the BranchPoint of every
    /// unloading contact, then the angles of eq. (15) of all of them at once (arguments \f$(0, 1)\f$, angle 0,
    /// where none is needed), then the forces, each unloading one at its BranchPoint with its angle.
    void forces(const S* y, S* f) const
    {
        if (!angles) {
            for (std::size_t j = 0; j <= n; ++j) f[j] = force(y, j);
            return;
        }
        bs.resize(n + 1);
        bx.resize(n + 1);
        bopen.resize(n + 1);
        ax.resize(n + 1);
        as.resize(n + 1);
        ath.resize(n + 1);
        for (std::size_t j = 0; j <= n; ++j) {
            ax[j] = S(0), as[j] = S(1);
            if (!is_unloading(j)) continue;
            const BranchPoint<S> b = branch_point(law_of(*md, static_cast<int>(j)), (*modes)[j], h_of(y, j));
            bs[j] = b.s, bx[j] = b.x, bopen[j] = b.opened;
            if (b.needs_angle()) ax[j] = b.x, as[j] = b.s15();
        }
        angles(ax.data(), as.data(), ath.data(), n + 1);
        for (std::size_t j = 0; j <= n; ++j) {
            if (!is_unloading(j)) {
                f[j] = force(y, j);
                continue;
            }
            // g_bracket() asks for the angle at exactly the arguments given to angles (b.x, b.s15()).
            const auto given = [&](const S&, const S&) { return ath[j]; };
            const BranchPoint<S> b{bs[j], bx[j], bopen[j] != 0};
            f[j] = unloading_force_at(law_of(*md, static_cast<int>(j)), (*modes)[j], b, given);
        }
    }
    /// Whether contact \p j is active and unloading (its force is eq. (15)).
    bool is_unloading(std::size_t j) const
    {
        return (*modes)[j].mode == Mode::unloading && contact_active(*md, static_cast<int>(j));
    }
    void rhs(const S* y, S* dy, S* f) const
    {
        ++*evals;
        forces(y, f);
        const S inv_T = S(1) / T;
        const S a_scale = S(1) / (md->m * V);
        for (std::size_t i = 0; i < n; ++i) {
            dy[i] = y[n + 1 + i] * inv_T;
            dy[n + 1 + i] = (f[i] - f[i + 1]) * a_scale;
        }
        if (md->hammer) {
            dy[n] = y[2 * n + 1] * inv_T;
            dy[2 * n + 1] = ((*hydraulic_on ? md->P : S(0)) - f[0]) / (md->M * V);
        } else {
            dy[n] = S(0);
            dy[2 * n + 1] = S(0);
        }
    }
};

/// A guard that may fire: contact j's guard g, or the hammer stop (contact -1).
struct Candidate {
    int contact;
    Guard guard;
};

/// Scaled value of a candidate at state \p y (positive: the mode is left). Every switching function is
/// a linear function of the state minus a constant, so its rate is the same function of \f$\dot y\f$.
template <class S> S candidate_value(const Scaled<S>& sys, const Candidate& c, const S* y)
{
    if (c.contact < 0) return -y[2 * sys.n + 1];
    const std::size_t j = static_cast<std::size_t>(c.contact);
    const ContactLaw<S>& law = law_of(*sys.md, c.contact);
    const ContactMode<S>& m = (*sys.modes)[j];
    if (guard_on_rate(c.guard)) return guard_value(c.guard, law, m, S(0), sys.hdot_scaled(y, j));
    return guard_value(c.guard, law, m, sys.h_of(y, j), S(0)) / sys.L;
}

/// Time derivative [1/s] of candidate_value() given \f$\dot y\f$ = \p dy.
template <class S> S candidate_rate(const Scaled<S>& sys, const Candidate& c, const S* dy)
{
    if (c.contact < 0) return -dy[2 * sys.n + 1];
    const std::size_t j = static_cast<std::size_t>(c.contact);
    if (guard_on_rate(c.guard)) return S(guard_sign(c.guard)) * sys.hdot_scaled(dy, j);
    return S(guard_sign(c.guard)) * sys.h_of(dy, j) / sys.L;
}

/// Cubic Hermite interpolant on \f$\theta \in [0, 1]\f$ of a switching function over a step, from its values
/// and rates at both ends (in double: it only seeds and screens, the roots are found on the step map).
struct Hermite {
    double a, b, c, d;  // p = a θ^3 + b θ^2 + c θ + d
    Hermite(double g0, double m0, double g1, double m1)
        : a(2 * g0 + m0 - 2 * g1 + m1), b(-3 * g0 - 2 * m0 + 3 * g1 - m1), c(m0), d(g0)
    {
    }
    double operator()(double t) const { return ((a * t + b) * t + c) * t + d; }
    /// Critical points in (0, 1), ascending (up to two).
    int critical(double out[2]) const
    {
        int k = 0;
        const double A = 3 * a, B = 2 * b, C = c;
        if (A == 0) {
            if (B != 0) {
                const double t = -C / B;
                if (t > 0 && t < 1) out[k++] = t;
            }
            return k;
        }
        const double disc = B * B - 4 * A * C;
        if (disc < 0) return 0;
        const double q = -0.5 * (B + std::copysign(std::sqrt(disc), B));
        double r1 = q / A, r2 = q != 0 ? C / q : r1;
        if (r1 > r2) std::swap(r1, r2);
        if (r1 > 0 && r1 < 1) out[k++] = r1;
        if (r2 > 0 && r2 < 1 && r2 != r1) out[k++] = r2;
        return k;
    }
    /// Largest value on (0, 1) at a critical point, and where (NaN when there is none).
    std::pair<double, double> interior_max() const
    {
        double cs[2];
        const int k = critical(cs);
        double best = -INFINITY, at = NAN;
        for (int i = 0; i < k; ++i)
            if ((*this)(cs[i]) > best) best = (*this)(cs[i]), at = cs[i];
        return {best, at};
    }
    /// First root in (0, 1] of p, given p(0) < 0 (1 when p stays negative on the grid of critical points).
    double first_root() const
    {
        double cs[2];
        const int k = critical(cs);
        double pts[4] = {0, 0, 0, 0};
        int m = 0;
        pts[m++] = 0;
        for (int i = 0; i < k; ++i) pts[m++] = cs[i];
        pts[m++] = 1;
        for (int i = 1; i < m; ++i) {
            if ((*this)(pts[i]) >= 0) {
                double lo = pts[i - 1], hi = pts[i];
                for (int it = 0; it < 60 && hi - lo > 1e-15; ++it) {
                    const double mid = 0.5 * (lo + hi);
                    ((*this)(mid) >= 0 ? hi : lo) = mid;
                }
                return hi;
            }
        }
        return 1;
    }
};

/// The event-locating driver, generic over the stepper \p B:
/// - `B::step(sys, y, t, dt, t_max, rejected)`: one accepted step from (y, t) of at most t_max - t,
///   dt the trial step in and the next trial step out;
/// - `B::fixed(sys, y0, t0, tau, y1)`: the same method over [t0, t0 + tau] without error control, for
///   root finding and dense output (tau at most the accepted step, so its error is at most the step's);
/// - `B::probe(sys, y0, t0, tau, y1)`: as fixed(), or cheaper with an error of the order of the tolerance
///   (EventsOptions::screen_probe);
/// - `B::reset()`: forget cached derivatives (called at every mode switch).
///
/// After each accepted step [t0, t1] every guard is screened: violated at t1, or (cubic Hermite of its
/// values and rates at both ends) possibly positive inside the step, confirmed by one fixed step there.
/// The earliest root of the confirmed guards is found by Newton's method on the step map
/// \f$G(\tau) = \max_e g_e(\Phi_\tau(y_0))\f$, seeded by the Hermite root and safeguarded by the bracket.
template <class S, class B, class Observer>
EventsStats<S> drive(B& backend, Scaled<S>& sys, EventsState<S>& st, const S& t_end, const S& rel_tol, const S& dt_sample,
                     Observer&& obs, const EventsOptions<S>& opt)
{
    using std::abs;
    const ChainModel<S>& md = *sys.md;
    const std::size_t n = sys.n;
    EventsStats<S> stats;
    sys.evals = &stats.rhs_evaluations;
    std::vector<S> y(sys.dim()), y0(sys.dim()), ytmp(sys.dim()), yhi(sys.dim()), dy0(sys.dim()), dy1(sys.dim()),
        dtmp(sys.dim()), ftmp(n + 1);
    const auto pack = [&](const EventsState<S>& s) {
        for (std::size_t i = 0; i < n; ++i) {
            y[i] = s.u[i] / sys.L;
            y[n + 1 + i] = s.v[i] / sys.V;
        }
        y[n] = s.uH / sys.L;
        y[2 * n + 1] = s.vH / sys.V;
    };
    // Fill the observer's fields of st from state vector yy at time tt.
    const auto fill = [&](const std::vector<S>& yy, const S& tt) {
        st.t = tt;
        st.u.resize(n), st.v.resize(n), st.h.resize(n + 1), st.hdot.resize(n + 1), st.f.resize(n + 1), st.F.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            st.u[i] = yy[i] * sys.L;
            st.v[i] = yy[n + 1 + i] * sys.V;
        }
        st.uH = yy[n] * sys.L;
        st.vH = yy[2 * n + 1] * sys.V;
        sys.forces(yy.data(), st.f.data());
        for (std::size_t j = 0; j <= n; ++j) {
            st.h[j] = sys.h_of(yy.data(), j);
            st.hdot[j] = sys.hdot_scaled(yy.data(), j) * sys.V;
        }
        for (std::size_t i = 0; i < n; ++i) st.F[i] = st.f[i] - st.f[i + 1];
        st.FH = md.hammer ? (st.hydraulic_on ? md.P : S(0)) - st.f[0] : S(0);
    };
    const auto track_f = [&](const S* f, const std::vector<S>& yy) {
        for (std::size_t j = 0; j <= n; ++j) stats.max_contact_force = std::max(stats.max_contact_force, f[j]);
        stats.max_compaction = std::max(stats.max_compaction, yy[n] * sys.L);
    };
    const auto track = [&](const std::vector<S>& yy) {
        sys.forces(yy.data(), ftmp.data());
        track_f(ftmp.data(), yy);
    };

    pack(st);
    S t = st.t;
    if (!(t_end > t))
        throw std::invalid_argument("integrate_events: t_end = " + std::to_string(to_double(t_end)) +
                                    " s: must exceed the start time st.t = " + std::to_string(to_double(t)) + " s");
    if (!(dt_sample >= S(0)))
        throw std::invalid_argument("integrate_events: dt_sample = " + std::to_string(to_double(dt_sample)) +
                                    " s: valid range [0, inf) (0: the end only)");
    const auto sample_time = [&](long long k) { return S(k) * dt_sample; };
    long long k_sample = -1;  // the first sample time at or after t
    if (dt_sample > S(0)) {
        k_sample = std::max<long long>(0, static_cast<long long>(to_double(t / dt_sample)) - 1);
        while (sample_time(k_sample) < t) ++k_sample;
    }
    const auto emit_samples = [&](const S& ta, const std::vector<S>& ya, const S& tb, const std::vector<S>& yb) {
        if (k_sample < 0) return;
        while (sample_time(k_sample) <= tb) {
            const S ts = sample_time(k_sample);
            if (ts >= ta) {
                if (ts == tb) ytmp = yb;
                else if (ts == ta) ytmp = ya;
                else {
                    backend.fixed(sys, ya, ta, ts - ta, ytmp);
                    ++stats.root_steps;
                    ++stats.sample_steps;
                }
                track(ytmp);
                fill(ytmp, ts);
                obs(ts, static_cast<const EventsState<S>&>(st));
            }
            ++k_sample;
        }
    };
    if (k_sample >= 0 && sample_time(k_sample) == t) {
        track(y);
        fill(y, t);
        obs(t, static_cast<const EventsState<S>&>(st));
        ++k_sample;
    }

    S dt = opt.dt_initial > S(0) ? opt.dt_initial : initial_step(md, st, sys.V, rel_tol);
    // Root-time resolution: far below the time in which the state moves by the tolerance (T rel_tol).
    const S t_res_tol = sys.T * rel_tol / S(1000);
    // EventsOptions::kink_roots: the resolution of a kink switch (unload: h0 fixed where hdot = 0;
    // replastify: h reaches h0). Both forces agree at the switch and differ in slope by dk <= k_max, so a
    // switch delta late costs a force error dk |h - h_c| <= dk |hdot| delta (replastify) or, with hdot = 0
    // there, dk |hddot| delta^2 / 2 and an h0 lower by |hddot| delta^2 / 2 (unload). Either perturbs the
    // velocities by about (dk/m) delta^2 V = (omega delta)^2 V, omega^2 = k_max/m of order 1/T^2 (k_max
    // is 1.7 k on the paper scene), and the overlaps by as much in units of L: with delta = sqrt(rel_tol) T
    // the perturbation is of order rel_tol, that of one step's local error.
    const S kink_res = sqrt_rn(rel_tol) * sys.T;
    const auto is_kink = [](const Candidate& c) {
        return c.contact >= 0 && (c.guard == Guard::hdot_negative || c.guard == Guard::h_above_h0);
    };
    // A guard whose cubic Hermite over the step comes within this fraction of its scale of 0 is checked on
    // the step map (the interpolant's error, about (omega dt)^4/384 of an oscillation's amplitude, reaches
    // 0.1 at omega dt = 2.5).
    const double screen_margin = opt.screen_margin;
    std::vector<Candidate> all, cands, fired;
    long long zero_events = 0;
    const long long zero_events_max = 4 * static_cast<long long>(n + 1) + 16;
    // Every guard of the current modes.
    const auto list_guards = [&]() {
        all.clear();
        for (std::size_t j = 0; j <= n; ++j) {
            const int jj = static_cast<int>(j);
            if (!contact_active(md, jj)) continue;
            const auto [g1, g2] = guards(law_of(md, jj), st.modes[j]);
            if (g1 != Guard::none) all.push_back(Candidate{jj, g1});
            if (g2 != Guard::none) all.push_back(Candidate{jj, g2});
        }
        if (md.hammer && !st.hammer_stopped) all.push_back(Candidate{-1, Guard::none});
    };
    // G and the rate of its maximiser at state yy with derivative dd.
    const auto G_of = [&](const S* yy, const S* dd, S& rate, int& arg) {
        S g = -std::numeric_limits<S>::infinity();
        arg = -1;
        for (std::size_t i = 0; i < cands.size(); ++i) {
            const S v = candidate_value(sys, cands[i], yy);
            if (v > g) g = v, arg = static_cast<int>(i);
        }
        rate = arg >= 0 && dd ? candidate_rate(sys, cands[std::size_t(arg)], dd) : S(0);
        return g;
    };

    sys.rhs(y.data(), dy0.data(), ftmp.data());
    track_f(ftmp.data(), y);
    while (t < t_end) {
        if (stats.steps_accepted + stats.steps_rejected > opt.max_steps)
            throw std::runtime_error("integrate_events: more than " + std::to_string(opt.max_steps) + " steps");
        y0 = y;
        const S t0 = t;
        backend.step(sys, y, t, dt, t_end, stats.steps_rejected);
        ++stats.steps_accepted;
        for (const S& x : y)
            if (!is_finite(x)) throw std::runtime_error("integrate_events: non-finite state at t = " + std::to_string(to_double(t)));
        sys.rhs(y.data(), dy1.data(), ftmp.data());
        const S T_step = t - t0;
        // Screen every guard: violated at the end, or a Hermite excursion above 0 inside the step.
        list_guards();
        cands.clear();
        S hi = T_step;
        bool hi_is_end = true;
        bool yhi_probe = false;  // yhi is a screen's probe (EventsOptions::screen_probe), not a fixed step
        double seed = 1;
        for (const Candidate& c : all) {
            const S g1 = candidate_value(sys, c, y.data());
            const S g0 = candidate_value(sys, c, y0.data());
            const double Td = to_double(T_step);
            const double m1 = Td * to_double(candidate_rate(sys, c, dy1.data()));
            const Hermite p(to_double(g0), Td * to_double(candidate_rate(sys, c, dy0.data())), to_double(g1), m1);
            if (g1 > S(0)) {
                cands.push_back(c);
                if (g0 < S(0)) seed = std::min(seed, p.first_root());
                continue;
            }
            if (!(g0 < S(0))) continue;
            if (c.contact >= 0 && !guard_changes_law(c.guard)) continue;
            const auto [pmax, at] = p.interior_max();
            const double scale = std::max({std::abs(p.d), std::abs(to_double(g1)), std::abs(p.c), std::abs(m1)});
            if (!(pmax > -screen_margin * scale)) continue;
            // Confirm on the step map: the guard at the interpolant's maximum, then (when its rate changes
            // sign across the step) at the maximum of the guard itself, by regula falsi on its rate.
            ++stats.screens;
            const auto eval = [&](const S& x, S& rate) {
                if (opt.screen_probe) backend.probe(sys, y0, t0, x, ytmp);
                else backend.fixed(sys, y0, t0, x, ytmp);
                ++stats.root_steps;
                ++stats.screen_steps;
                sys.rhs(ytmp.data(), dtmp.data(), ftmp.data());
                rate = candidate_rate(sys, c, dtmp.data());
                return candidate_value(sys, c, ytmp.data());
            };
            S x = S(at) * T_step, rate;
            S g = eval(x, rate);
            if (!(g > S(0)) && p.c > 0 && m1 < 0) {
                S lo = S(0), rlo = candidate_rate(sys, c, dy0.data()), up = T_step, rup = candidate_rate(sys, c, dy1.data());
                int side = 0;
                for (int it = 0; it < 8 && !(g > S(0)); ++it) {
                    // Illinois: when the same end moves twice, halve the stored rate of the other.
                    if (rate > S(0)) {
                        lo = x, rlo = rate;
                        if (side == -1) rup /= S(2);
                        side = -1;
                    } else {
                        up = x, rup = rate;
                        if (side == 1) rlo /= S(2);
                        side = 1;
                    }
                    const S xn = lo - rlo * (up - lo) / (rup - rlo);  // Illinois regula falsi on the rate
                    if (!(xn > lo && xn < up) || abs(xn - x) <= S(1e-6) * T_step) break;
                    x = xn;
                    g = eval(x, rate);
                }
            }
            if (g > S(0)) {
                cands.push_back(c);
                seed = std::min(seed, std::min(p.first_root(), to_double(x / T_step)));
                if (x < hi) hi = x, hi_is_end = false, yhi = ytmp, yhi_probe = opt.screen_probe;
            }
        }
        if (cands.empty()) {
            zero_events = 0;
            emit_samples(t0, y0, t, y);
            track_f(ftmp.data(), y);
            std::swap(dy0, dy1);
            continue;
        }
        if (hi_is_end) yhi = y;
        S rate;
        int arg;
        const S G0 = G_of(y0.data(), nullptr, rate, arg);
        S tau;
        if (!(G0 < S(0))) {
            tau = S(0);
            yhi = y0;
        } else {
            // Newton on G(tau), safeguarded by the bracket [lo, hi] with G(lo) < 0 <= G(hi).
            S lo = S(0), Glo = G0;
            S Ghi = G_of(yhi.data(), nullptr, rate, arg);
            S res = std::max(t_res_tol, S(8) * eps<S>() * abs(t));
            S g_res = rel_tol / S(1000);
            // EventsOptions::kink_roots, when every candidate is a kink (unload, replastify): the root to
            // kink_res in time, every iterate aimed res/2 past the linearised root so that one lands within
            // (0, res] after it, and no test on g (its scale is not that of the time).
            S push = S(0);
            if (opt.kink_roots && std::all_of(cands.begin(), cands.end(), is_kink)) {
                res = std::max(res, kink_res);
                g_res = S(-1);
                push = res / S(2);
            }
            S x = S(seed) * T_step + push;
            if (!(x > lo && x < hi)) x = (lo + hi) / S(2);
            S last = std::numeric_limits<S>::infinity();
            for (int it = 0; it < 200; ++it) {
                backend.fixed(sys, y0, t0, x, ytmp);
                ++stats.root_steps;
                sys.rhs(ytmp.data(), dtmp.data(), ftmp.data());
                const S g = G_of(ytmp.data(), dtmp.data(), rate, arg);
                if (!(g < S(0))) {
                    hi = x, Ghi = g, yhi = ytmp, yhi_probe = false;
                    // Converged in time, or the state is within g_res of the switching surface: switching
                    // there changes the trajectory by no more than a local error of the step does.
                    if (abs(last) <= res || hi - lo <= res || g <= g_res) break;
                    if (push > S(0) && rate > S(0) && g / rate <= res) break;  // within res after the root
                } else {
                    lo = x, Glo = g;
                    if (hi - lo <= res) break;
                }
                S next = rate > S(0) ? x - g / rate + push : std::numeric_limits<S>::quiet_NaN();
                if (g < S(0) && abs(next - x) <= res) next = x + res;  // step across the root
                if (!(next > lo && next < hi)) {
                    next = lo - Glo * (hi - lo) / (Ghi - Glo);  // regula falsi
                    if (!(next > lo && next < hi) || it % 4 == 3) next = (lo + hi) / S(2);
                }
                last = next - x;
                x = next;
            }
            tau = hi;
            if (yhi_probe) {  // the root is a screen's point: its state by a fixed step, as every other root's
                backend.fixed(sys, y0, t0, hi, yhi);
                ++stats.root_steps;
            }
        }
        if (tau == S(0)) {
            if (++zero_events > zero_events_max)
                throw std::runtime_error("integrate_events: switches keep firing at t = " + std::to_string(to_double(t0)) +
                                         " s without time advancing (Zeno behaviour)");
        } else {
            zero_events = 0;
        }
        y = yhi;
        t = t0 + tau;
        emit_samples(t0, y0, t, y);
        // The maximiser at the root switches, and every candidate not below 0 there (simultaneous roots).
        G_of(y.data(), nullptr, rate, arg);
        fired.clear();
        for (std::size_t i = 0; i < cands.size(); ++i)
            if (static_cast<int>(i) == arg || !(candidate_value(sys, cands[i], y.data()) < S(0))) fired.push_back(cands[i]);
        track(y);
        for (const Candidate& c : fired) {
            ++stats.events_located;
            if (c.contact < 0) {
                st.hammer_stopped = true;
                stats.hammer_stop_time = t;
                if (md.hydraulic == HydraulicMode::until_stop) st.hydraulic_on = false;
                if (opt.log) opt.log->push_back(EventRecord<S>{t, -1, Guard::none, y[n] * sys.L});
            } else {
                const std::size_t j = static_cast<std::size_t>(c.contact);
                const S h = sys.h_of(y.data(), j);
                st.modes[j] = switch_mode(c.guard, law_of(md, c.contact), st.modes[j], h);
                if (opt.log) opt.log->push_back(EventRecord<S>{t, c.contact, c.guard, h});
            }
        }
        backend.reset();
        sys.rhs(y.data(), dy0.data(), ftmp.data());
    }
    fill(y, t);
    if (k_sample < 0 || sample_time(k_sample - 1) != t) obs(t, static_cast<const EventsState<S>&>(st));
    return stats;
}

} // namespace detail

/// The relative part of the error weight, \f$100\epsilon\f$: the tolerance of component i is
/// \f$\mathrm{rel\_tol} + 100\epsilon|y_i|\f$. Without it a rel_tol below the rounding of the largest
/// scaled displacements (up to 125 in the paper scene, so about 3e-14 in double) would be unreachable: the
/// error estimate would be rounding noise and the step size would collapse.
template <class S> S rounding_floor() { return S(100) * eps<S>(); }

/// How OdeintRkf78 estimates the local error.
enum class ErrorEstimate : std::uint8_t {
    /// Step doubling: one step of \f$\Delta t\f$ against two of \f$\Delta t/2\f$, the pair kept. If the local
    /// error is \f$C\Delta t^p\f$, the pair's is \f$|y_{2\times\Delta t/2} - y_{\Delta t}|/(2^{p-1} - 1)\f$: \f$p = 9\f$ where
    /// the solution is smooth, but down to \f$p = 2.75\f$ in the steps next to a touch or an opening with
    /// adhesion (\f$F \propto h^{3/4}\f$, so \f$\ddot u \propto t^{3/4}\f$), where Richardson's 1/255 would
    /// under-estimate the error up to 100-fold. The difference itself is taken as the estimate: it bounds
    /// the pair's error for every \f$p \ge 2\f$. Three steps per attempt, but the estimate sees every term
    /// of the local error (default).
    richardson,
    /// Fehlberg's embedded 7th-order solution (Odeint's controlled_runge_kutta). Cheaper, but its
    /// estimate \f$\tfrac{41}{840}(k_1 + k_{11} - k_{12} - k_{13})\Delta t\f$ vanishes where a component's
    /// rate depends on time only (\f$k_1 = k_{12}\f$, \f$k_{11} = k_{13}\f$): a contact driven by its
    /// neighbour's motion is nearly such a quadrature, and the error it misses made the force histories
    /// converge like tol^0.45 on the paper scene (docs/events.md).
    embedded,
};

/// Odeint's Runge-Kutta-Fehlberg 7(8) (runge_kutta_fehlberg78, 8th-order propagation) with a step-size
/// controller, for detail::drive(). The error norm is \f$\max_i |e_i| / (\epsilon + 100\epsilon_S|y_i|)\f$,
/// \f$\epsilon\f$ = rel_tol (rounding_floor()), on the scaled state: an absolute tolerance in units of L and V, i.e. relative to the scales of the
/// overlaps and velocities (a tolerance relative to each displacement would let the overlaps, small
/// differences of displacements up to 100 L in the paper scene, err by 100 rel_tol L).
template <class S> struct OdeintRkf78 {
    using vec = std::vector<S>;
    using stepper_type = boost::numeric::odeint::runge_kutta_fehlberg78<vec, S, vec, S>;
    using checker_type = boost::numeric::odeint::default_error_checker<S, typename stepper_type::algebra_type,
                                                                        typename stepper_type::operations_type>;
    using controlled_type = boost::numeric::odeint::controlled_runge_kutta<stepper_type, checker_type>;
    controlled_type controlled;
    stepper_type rk;
    ErrorEstimate estimate;
    S tol;
    std::vector<S> f_scratch, y_full, y_half, y_two;

    OdeintRkf78(const S& tol_, ErrorEstimate e)
        : controlled(checker_type(tol_, rounding_floor<S>(), S(1), S(0))), estimate(e), tol(tol_)
    {
    }

    struct Rhs {
        detail::Scaled<S>* sys;
        std::vector<S>* f;
        void operator()(const vec& y, vec& d, const S&) const
        {
            f->resize(sys->n + 1);
            sys->rhs(y.data(), d.data(), f->data());
        }
    };
    /// Two steps of half the length (the propagated solution of the richardson estimate).
    void two_halves(const Rhs& rhs, const vec& y0, const S& t0, const S& dt, vec& out)
    {
        const S h = dt / S(2);
        y_half.resize(y0.size());
        out.resize(y0.size());
        rk.do_step(rhs, y0, t0, y_half, h);
        rk.do_step(rhs, y_half, t0 + h, out, dt - h);
    }
    void step(detail::Scaled<S>& sys, vec& y, S& t, S& dt, const S& t_max, long long& rejected)
    {
        using boost::numeric::odeint::success;
        using std::abs;
        const Rhs rhs{&sys, &f_scratch};
        for (int tries = 0; tries < 10000; ++tries) {
            if (dt > t_max - t) dt = t_max - t;
            if (estimate == ErrorEstimate::embedded) {
                if (controlled.try_step(rhs, y, t, dt) == success) {
                    if (t_max - t < eps<S>() * t_max) t = t_max;
                    return;
                }
                ++rejected;
                continue;
            }
            y_full.resize(y.size());
            rk.do_step(rhs, y, t, y_full, dt);
            two_halves(rhs, y, t, dt, y_two);
            S err = S(0);
            for (std::size_t i = 0; i < y.size(); ++i) {
                const S e = abs(y_two[i] - y_full[i]);
                err = std::max(err, e / (tol + rounding_floor<S>() * abs(y[i])));
            }
            const double ed = to_double(err);
            if (ed <= 1.0) {
                y.swap(y_two);
                t += dt;
                if (t_max - t < eps<S>() * t_max) t = t_max;
                // Odeint's default adjustment: grow by 0.9 err^{-1/(p+1)} (p = 8), at most 5x.
                const double grow = ed < 0.5 ? std::min(5.0, 0.9 * std::pow(std::max(ed, 1e-300), -1.0 / 9.0)) : 1.0;
                dt *= S(grow);
                return;
            }
            ++rejected;
            dt *= S(std::max(0.2, 0.9 * std::pow(ed, -1.0 / 8.0)));
        }
        throw std::runtime_error("integrate_events: the step size control failed 10000 times at t = " +
                                 std::to_string(to_double(t)));
    }
    void fixed(detail::Scaled<S>& sys, const vec& y0, const S& t0, const S& tau, vec& y1)
    {
        const Rhs rhs{&sys, &f_scratch};
        y1.resize(y0.size());
        if (estimate == ErrorEstimate::embedded) rk.do_step(rhs, y0, t0, y1, tau);
        else two_halves(rhs, y0, t0, tau, y1);
    }
    /// One step of the method over [t0, t0 + tau] (EventsOptions::screen_probe): with step doubling, the
    /// single step whose difference from the two halves the error control held within the tolerance, so
    /// its error is of the order of the tolerance, at half the cost of fixed().
    void probe(detail::Scaled<S>& sys, const vec& y0, const S& t0, const S& tau, vec& y1)
    {
        const Rhs rhs{&sys, &f_scratch};
        y1.resize(y0.size());
        rk.do_step(rhs, y0, t0, y1, tau);
    }
    void reset() {}
};

/// The time scales of detail::Scaled for a chain and its initial state.
template <class S> detail::Scaled<S> make_scaled(const ChainModel<S>& md, const EventsState<S>& st)
{
    using std::abs;
    using std::sqrt;
    detail::Scaled<S> sys{};
    sys.md = &md;
    sys.modes = &st.modes;
    sys.hydraulic_on = &st.hydraulic_on;
    sys.n = static_cast<std::size_t>(md.n);
    sys.T = sqrt(md.m / md.pp.k);
    S V = abs(st.vH);
    for (const S& v : st.v) V = std::max(V, abs(v));
    sys.V = V > S(0) ? V : S(1);
    sys.L = sys.V * sys.T;
    return sys;
}

// integrate_events(), declared and documented in events_api.hpp.
template <class S>
EventsStats<S> integrate_events(const ChainModel<S>& md, EventsState<S>& st, S t_end, S rel_tol, S dt_sample,
                                const std::type_identity_t<EventsObserver<S>>& obs, const EventsOptions<S>& opt)
{
    if (!(rel_tol > S(0)) || !(rel_tol < S(1)))
        throw std::invalid_argument("integrate_events: rel_tol = " + std::to_string(to_double(rel_tol)) +
                                    ": valid range (0, 1)");
    detail::Scaled<S> sys = make_scaled(md, st);
    sys.angles = opt.angles;
    OdeintRkf78<S> backend(rel_tol, opt.embedded_error ? ErrorEstimate::embedded : ErrorEstimate::richardson);
    return detail::drive(backend, sys, st, t_end, rel_tol, dt_sample, obs, opt);
}

} // namespace shockchain::events
