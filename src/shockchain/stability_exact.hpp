#pragma once
/// \file
/// The exact stability limit of the central-difference scheme, eqs. (17)-(18) of \cite shoaib2011, for
/// the chain linearised at its current state: \f$\Delta t_{crit} = 2/\sqrt{\lambda_{max}}\f$ with
/// \f$\lambda_{max}\f$ the largest eigenvalue of \f$M^{-1}K\f$, \f$K\f$ the tangent stiffness matrix of the
/// contacts. For a chain \f$K\f$ is tridiagonal, and \f$M^{-1}K\f$ is similar to the symmetric tridiagonal
/// \f$M^{-1/2}KM^{-1/2}\f$, whose eigenvalues Eigen's SelfAdjointEigenSolver::computeFromTridiagonal()
/// gives directly. timestep_eq19.hpp's Gershgorin bound is an upper bound of the same \f$\lambda_{max}\f$.
///
/// Computed in double: it is a reported diagnostic and a starting step, not part of the state.

#include "shockchain/chain.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace shockchain {

/// Eigenvalues, ascending, of \f$M^{-1/2}KM^{-1/2}\f$ for bodies of masses \p masses in a line, with
/// springs \p k: `k[i]` joins body i-1 and body i, `k[0]` ties body 0 to a fixed support and
/// `k[N]` body N-1 (0 for a free end). \p k has one entry more than \p masses.
/// \f[ T_{ii} = \frac{k_i + k_{i+1}}{m_i}, \qquad T_{i,i+1} = -\frac{k_{i+1}}{\sqrt{m_i m_{i+1}}} \f]
inline Eigen::VectorXd chain_eigenvalues(const std::vector<double>& masses, const std::vector<double>& k)
{
    const std::size_t n = masses.size();
    if (n == 0 || k.size() != n + 1) throw std::invalid_argument("chain_eigenvalues: need N masses and N+1 springs");
    Eigen::VectorXd diag(static_cast<Eigen::Index>(n));
    Eigen::VectorXd sub(static_cast<Eigen::Index>(n > 1 ? n - 1 : 0));
    for (std::size_t i = 0; i < n; ++i) {
        diag(static_cast<Eigen::Index>(i)) = (k[i] + k[i + 1]) / masses[i];
        if (i + 1 < n) sub(static_cast<Eigen::Index>(i)) = -k[i + 1] / std::sqrt(masses[i] * masses[i + 1]);
    }
    if (n == 1) return diag;
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es;
    es.computeFromTridiagonal(diag, sub, Eigen::EigenvaluesOnly);
    if (es.info() != Eigen::Success) throw std::runtime_error("chain_eigenvalues: the tridiagonal QR did not converge");
    return es.eigenvalues();
}

/// Largest eigenvalue of the chain \p md linearised with contact stiffnesses \p k_contact (0..N, e.g.
/// ChainState::k_rep, or events::mode_stiffness_repulsive() per contact) [1/s^2]. The hammer, when
/// present, is body 0 (mass M, free on its far side); the wall is a fixed support.
template <class S, class Alloc> double chain_lambda_max(const ChainModel<S>& md, const std::vector<S, Alloc>& k_contact)
{
    const std::size_t n = static_cast<std::size_t>(md.n);
    if (k_contact.size() != n + 1) throw std::invalid_argument("chain_lambda_max: need one stiffness per contact 0..N");
    std::vector<double> masses, k;
    const double kw = md.wall ? to_double(k_contact[n]) : 0.0;
    if (md.hammer) {
        masses.push_back(to_double(md.M));
        k.push_back(0.0);  // the hammer's free side
    }
    k.push_back(md.hammer ? to_double(k_contact[0]) : 0.0);  // tool contact, or particle 1's free end
    for (std::size_t i = 0; i < n; ++i) {
        masses.push_back(to_double(md.m));
        k.push_back(i + 1 < n ? to_double(k_contact[i + 1]) : kw);
    }
    const Eigen::VectorXd ev = chain_eigenvalues(masses, k);
    return ev(ev.size() - 1);
}

/// Exact critical step \f$2/\sqrt{\lambda_{max}}\f$ of the central-difference scheme for the linearised
/// chain [s]; infinity when no contact is loaded.
template <class S, class Alloc> double critical_step_exact(const ChainModel<S>& md, const std::vector<S, Alloc>& k_contact)
{
    const double lam = chain_lambda_max(md, k_contact);
    return lam > 0 ? 2.0 / std::sqrt(lam) : INFINITY;
}

/// The Gershgorin bound of simulate.hpp's monitor for the same stiffnesses (timestep_eq19.hpp):
/// \f$2/\sqrt{\max_i \lambda_i}\f$, \f$\lambda_i = 2(k_i + k_{i+1})/m\f$ and \f$2k_0/M\f$ for the hammer [s].
template <class S, class Alloc> double critical_step_gershgorin(const ChainModel<S>& md, const std::vector<S, Alloc>& k_contact)
{
    const std::size_t n = static_cast<std::size_t>(md.n);
    double lam = 0;
    for (std::size_t i = 0; i < n; ++i)
        lam = std::max(lam, 2.0 * (to_double(k_contact[i]) + to_double(k_contact[i + 1])) / to_double(md.m));
    if (md.hammer) lam = std::max(lam, 2.0 * to_double(k_contact[0]) / to_double(md.M));
    return lam > 0 ? 2.0 / std::sqrt(lam) : INFINITY;
}

} // namespace shockchain
