#pragma once
/// \file
/// The adhesion traction of Mesarovic & Johnson (2000), the second term of eq. (15) of \cite shoaib2011,
/// and its use on the loading branches (the paper's remark after eq. (16) and in section 3).

#include "shockchain/scalar.hpp"

namespace shockchain::adhesion {

/// Adhesion coefficient \f$A = 2\sqrt{2\pi w E^*}\f$ of the traction term in eq. (15).
/// \param w work of adhesion [J/m^2] \param E_star [Pa] \return \f$A\f$ [N m^{-3/2}]
template <class S> S coefficient(const S& w, const S& E_star)
{
    return S(2) * sqrt_rn(S(2) * pi<S>() * w * E_star);
}

/// Adhesive force at contact radius \p a, the second term of eq. (15), a tension:
/// \f[ F_{ad} = -2\sqrt{2\pi w E^*}\, a^{3/2} = -A\,a^{3/2} \f]
/// \note Deviation: the paper adds this term to the elastic eq. (3) and plastic eq. (8) loading forces
/// too ("the second term must be included in elastic and plastic loading equations"); we follow it, with
/// \f$a\f$ the contact radius of the branch (see docs/ambiguities.md A2).
template <class S> S force(const S& A, const S& a)
{
    return -A * a * sqrt_rn(a);
}

/// Derivative of force() with respect to the contact radius: \f$-\tfrac32 A a^{1/2}\f$.
template <class S> S dforce_da(const S& A, const S& a)
{
    return -S(3) / S(2) * A * sqrt_rn(a);
}

/// Work of the adhesive force along a loading branch whose contact radius is \f$a^2 = \beta R_0 h\f$
/// (\f$\beta = 1\f$ Hertz, \f$\beta = 2c^2\f$ plastic eq. (9)), from 0 to \p h:
/// \f[ \int_0^h -A(\beta R_0 h')^{3/4}\,dh' = -\tfrac47 A (\beta R_0)^{3/4} h^{7/4} \f]
template <class S> S loading_energy(const S& A, const S& beta_R0, const S& h)
{
    const S q = sqrt_rn(beta_R0 * h);  // the contact radius a
    return -S(4) / S(7) * A * q * sqrt_rn(q) * h;
}

} // namespace shockchain::adhesion
