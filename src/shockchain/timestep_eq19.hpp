#pragma once
/// \file
/// The time step of eq. (19) of \cite shoaib2011 and the stability limit of the central-difference
/// scheme for the current contact stiffnesses.

#include "shockchain/scalar.hpp"

namespace shockchain {

/// Time step of eq. (19) (Cundall & Strack 1979; O'Sullivan & Bray 2004):
/// \f[ \Delta t = f_t \sqrt{\frac{m}{k}} \f]
/// \param f_t correction factor (paper: 0.01) \param m mass of the lightest particle [kg]
/// \param k contact stiffness, eq. (10) [N/m]
template <class S> S dt_eq19(const S& f_t, const S& m, const S& k)
{
    return f_t * sqrt_rn(m / k);
}

/// Critical step of the central-difference scheme (eqs. (17)-(18)) for a body of mass \p m held by
/// springs of total stiffness \p k_sum on both sides. Its stiffness-matrix row, by Gershgorin's theorem,
/// bounds the largest eigenvalue of \f$M^{-1}K\f$ by \f$\lambda_i = 2 k_{sum}/m\f$, and the scheme is stable
/// for \f$\Delta t < 2/\sqrt{\lambda_{max}}\f$ (exact for a uniform infinite chain, \f$\omega_{max}^2 = 4k/m\f$).
/// Returns \f$\lambda_i\f$; the limit is \f$\Delta t_{crit} = 2/\sqrt{\max_i \lambda_i}\f$.
template <class S> S gershgorin_lambda(const S& k_sum, const S& m) { return S(2) * k_sum / m; }

} // namespace shockchain
