#pragma once
/// \file
/// Storåkers plastic loading, eqs. (4)-(10) of \cite shoaib2011 (Storåkers, Biwa & Larsson 1997).

#include "shockchain/scalar.hpp"

namespace shockchain::storakers {

/// Prefactor of the power-law-hardening plastic force, eq. (6), for a material obeying eq. (4),
/// \f$\sigma = \sigma_0 \varepsilon^M\f$:
/// \f[ \eta = 2^{1-M/2}\, 3^{1-M}\, \pi\, c^{2+M}\, \sigma_0\, R_0^{1-M/2} \f]
/// \param M hardening exponent [-] \param c2 \f$c^2\f$ [-] \param sigma0 [Pa] \param R0 [m]
template <class S> S eta(const S& M, const S& c2, const S& sigma0, const S& R0)
{
    using std::pow;
    const S c = sqrt_rn(c2);
    return pow(S(2), S(1) - M / S(2)) * pow(S(3), S(1) - M) * pi<S>() * pow(c, S(2) + M) * sigma0 *
           pow(R0, S(1) - M / S(2));
}

/// Plastic force with hardening, eq. (5):
/// \f[ F_p = \eta\, h^{(2+M)/2} \f]
template <class S> S force_hardening(const S& eta_, const S& M, const S& h)
{
    using std::pow;
    return eta_ * pow(h, (S(2) + M) / S(2));
}

/// Plastic stiffness with hardening, the derivative of eq. (5):
/// \f[ \frac{dF_p}{dh} = \tfrac{2+M}{2}\,\eta\, h^{M/2} \f]
template <class S> S stiffness_hardening(const S& eta_, const S& M, const S& h)
{
    using std::pow;
    return (S(2) + M) / S(2) * eta_ * pow(h, M / S(2));
}

/// Perfectly plastic contact stiffness, eq. (10) (eq. (6) with \f$M = 0\f$, \f$\sigma_0=\sigma_y\f$, eq. (7)):
/// \f[ k = 6\pi c^2 \sigma_y R_0 \f]
template <class S> S stiffness(const S& c2, const S& sigma_y, const S& R0)
{
    return S(6) * pi<S>() * c2 * sigma_y * R0;
}

/// Perfectly plastic force, eq. (8):
/// \f[ F_p = 6\pi c^2 \sigma_y R_0\, h = k\,h \f]
template <class S> S force(const S& c2, const S& sigma_y, const S& R0, const S& h)
{
    return stiffness(c2, sigma_y, R0) * h;
}

/// Plastic contact radius, eq. (9):
/// \f[ a = \sqrt{2 c^2 R_0 h} \f]
template <class S> S contact_radius(const S& c2, const S& R0, const S& h)
{
    return sqrt_rn(S(2) * c2 * R0 * h);
}

/// Work of the perfectly plastic force eq. (8) from \p h1 to \p h2 (repulsive part):
/// \f[ \int_{h_1}^{h_2} k h\,dh = \tfrac{k}{2}(h_2^2 - h_1^2) \f]
template <class S> S work(const S& k, const S& h1, const S& h2) { return k / S(2) * (h2 - h1) * (h2 + h1); }

/// Overlap at which the plastic force eq. (8) first equals the Hertz force eq. (3)
/// (repulsive parts, the default switch rule, docs/ambiguities.md A1):
/// \f[ k h_y = \tfrac43 E^*\sqrt{R_0}\,h_y^{3/2} \;\Rightarrow\; h_y = R_0\left(\frac{9\pi c^2\sigma_y}{2E^*}\right)^2 \f]
template <class S> S yield_overlap(const S& E_star, const S& c2, const S& sigma_y, const S& R0)
{
    const S q = S(9) * pi<S>() * c2 * sigma_y / (S(2) * E_star);
    return R0 * q * q;
}

} // namespace shockchain::storakers
