#pragma once
/// \file
/// The fast backend's numerical guards: NumericalGuards with the stability margin evaluated only where
/// it can change a result. The margin \f$2/\sqrt\lambda/\Delta t\f$ is a non-increasing function of the
/// Gershgorin bound \f$\lambda\f$ (a square root, a division into 2 and a division by \f$\Delta t\f$, each
/// correctly rounded and so monotone), so:
/// - the smallest margin of the run is the margin of the largest \f$\lambda\f$, and no margin is below
///   1 unless that one is: the guard evaluates the margin, records it and tests it only at a step whose
///   \f$\lambda\f$ exceeds every earlier one;
/// - the margin of the last step, which a frame reads, is evaluated at the frame from that step's
///   \f$\lambda\f$.
/// Every recorded margin and every error is the reference's, bit for bit (tests/fast/). An error's
/// message names a contact's stiffness and regime, which fast::hertz_step() leaves to
/// fast::Backend::sync_histories(): simulate() catches the error, syncs and calls step() again, and the
/// second call (whose \f$\lambda\f$ is again above every earlier one) throws the reference's message.

#include "shockchain/observers.hpp"

namespace shockchain::fast {

/// NumericalGuards of the fast backend (above).
template <class S> class Guards : public NumericalGuards<S> {
    using Base = NumericalGuards<S>;

public:
    explicit Guards(const RunSetup<S>& r) : Base(r) {}

    /// As NumericalGuards::step().
    void step(const ChainState<S>& st, double t, const StepScan<S>& sc)
    {
        this->finite(st, t, sc);
        lam_last_ = this->lambda(st, sc.k_pair_max);
        if (lam_last_ >= S(0) && lam_last_ <= lam_max_) return;  // a margin no smaller than the smallest
        this->stability(st, t, sc.k_pair_max, lam_last_);       // records the margin; throws below 1
        lam_max_ = lam_last_;  // after the test: a repeated step() (simulate()'s error path) throws again
    }

    /// As NumericalGuards::frame(), with the last step's margin evaluated now.
    void frame(const ChainState<S>& st, double t)
    {
        this->step_margin_ = this->margin_of(lam_last_);
        Base::frame(st, t);
    }

private:
    S lam_last_ = S(0);  ///< the Gershgorin bound of the last step
    S lam_max_ = S(0);   ///< the largest Gershgorin bound of any step so far
};

} // namespace shockchain::fast
