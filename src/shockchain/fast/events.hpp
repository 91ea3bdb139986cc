#pragma once
/// \file
/// The fast backend of the events integrator (`time.integrator = events` with `--backend fast`): the
/// same hybrid system, stepper and error control as the reference (integrate_events.hpp), with four
/// changes that cut the work per regime switch, each held to the reference by tests/fast/:
/// - the kink switches (unload, replastify) located to \f$\sqrt{\mathrm{rel\_tol}}\,T\f$ in time, where a
///   late switch perturbs the trajectory by \f$O(\mathrm{rel\_tol})\f$ (EventsOptions::kink_roots, whose
///   comment in detail::drive() derives it), instead of \f$10^{-3}\,T\,\mathrm{rel\_tol}\f$: about 1.5 fixed
///   steps per switch instead of 3;
/// - the excursion screen at 0.01 of a guard's scale instead of 0.1: the cubic Hermite interpolant of a
///   step errs by about \f$(\omega\Delta t)^4/384\f$ of the amplitude, \f$2\times10^{-4}\f$ at the
///   \f$\omega\Delta t \le (9!\,\mathrm{rel\_tol})^{1/9} = 0.54\f$ that the error control allows an order-8 step at
///   rel_tol 1e-8 (and \f$2\times10^{-3}\f$ at 1e-6), so 0.01 still leaves a factor 5-50; docs/events.md
///   reports the event counts of both margins;
/// - the screen's confirmations by single-step probes (EventsOptions::screen_probe);
/// - in double, the angle of eq. (15) by atan_unit (within 0.91 ulp) instead of the library atan2 (within
///   1 ulp; 58 % of the reference's right-hand side on the paper scene), for all unloading contacts at once.
/// Every switch the reference locates is still located (the tests compare them contact by contact), and
/// the results agree with the reference within the tolerance of the run, not bit for bit (docs/events.md).

#include "shockchain/events/events_api.hpp"
#include "shockchain/fast/atan_unit.hpp"

#include <cstddef>
#include <type_traits>

namespace shockchain::fast {

/// \f$\theta_i = \arcsin x_i = \operatorname{atan2}(x_i, s_i)\f$, \f$i < n\f$, by atan_unit: the angles of eq. (15)
/// of the fast events backend (EventsOptions::angles), in vector instructions (`omp simd`: atan2_unit()
/// has no branch and no call, and each angle is independent of the others).
inline void unloading_angles(const double* x, const double* s, double* theta, std::size_t n)
{
#pragma omp simd
    for (std::size_t i = 0; i < n; ++i) theta[i] = atan_unit::atan2_unit(x[i], s[i]);
}

/// The excursion-screen margin of the fast events backend (file comment).
inline constexpr double events_screen_margin = 0.01;

/// \p opt with the fast backend's settings (file comment); the event log and the limits are kept.
template <class S> events::EventsOptions<S> events_options(events::EventsOptions<S> opt)
{
    opt.kink_roots = true;
    opt.screen_probe = true;
    opt.screen_margin = events_screen_margin;
    if constexpr (std::is_same_v<S, double>) opt.angles = &unloading_angles;
    return opt;
}

} // namespace shockchain::fast
