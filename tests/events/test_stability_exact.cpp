/// \file
/// src/shockchain/stability_exact.hpp: the eigenvalues of the mass-weighted stiffness tridiagonal against
/// the closed forms of uniform chains, and the exact limit against the Gershgorin bound it refines.
///
/// Closed forms (N equal masses m, equal springs k; by the ansatz u_i = sin(i theta)):
/// - both ends fixed (N+1 springs): lambda_j = (4k/m) sin^2(j pi / (2(N+1))), j = 1..N;
/// - first end free, last fixed (N springs): lambda_j = (4k/m) sin^2((2j-1) pi / (2(2N+1))), j = 1..N.
/// Checked by hand for N = 1 (k/m free-fixed, 2k/m fixed-fixed) and N = 2 fixed-fixed (k/m, 3k/m).
/// Tolerance: the implicit symmetric tridiagonal QR is backward stable, each eigenvalue within
/// c N eps ||T||_2 with a modest c (Wilkinson); ||T||_2 <= 4k/m here; c = 4 is taken.
#include "shockchain/stability_exact.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

using namespace shockchain;

namespace {
const double eps_d = std::numeric_limits<double>::epsilon();
}

TEST_CASE("uniform fixed-fixed chain: every eigenvalue is (4k/m) sin^2(j pi / 2(N+1))", "[unit]")
{
    for (const int N : {1, 2, 3, 10, 101, 1000}) {
        const double m = 1.4137e-9, k = 98385.3;
        const std::vector<double> masses(std::size_t(N), m), springs(std::size_t(N) + 1, k);
        const Eigen::VectorXd ev = chain_eigenvalues(masses, springs);
        REQUIRE(ev.size() == N);
        for (int j = 1; j <= N; ++j) {
            const double s = std::sin(j * std::numbers::pi / (2.0 * (N + 1)));
            const double exact = 4 * k / m * s * s;
            CAPTURE(N, j);
            REQUIRE(std::abs(ev(j - 1) - exact) <= 4 * N * eps_d * 4 * k / m);
        }
    }
}

TEST_CASE("uniform free-fixed chain: every eigenvalue is (4k/m) sin^2((2j-1) pi / 2(2N+1))", "[unit]")
{
    for (const int N : {1, 2, 5, 100}) {
        const double m = 2.0, k = 3.0;
        std::vector<double> masses(std::size_t(N), m), springs(std::size_t(N) + 1, k);
        springs[0] = 0;  // free first end
        const Eigen::VectorXd ev = chain_eigenvalues(masses, springs);
        for (int j = 1; j <= N; ++j) {
            const double s = std::sin((2 * j - 1) * std::numbers::pi / (2.0 * (2 * N + 1)));
            CAPTURE(N, j);
            REQUIRE(std::abs(ev(j - 1) - 4 * k / m * s * s) <= 4 * N * eps_d * 4 * k / m);
        }
    }
}

TEST_CASE("chain_lambda_max maps a ChainModel onto the tridiagonal: hammer free, wall fixed", "[unit]")
{
    // 3 particles of mass m, a hammer of mass m: with every contact stiffness k it is the free-fixed chain
    // of 4 equal masses.
    ChainModel<double> md;
    md.n = 3;
    md.m = 2.0;
    md.M = 2.0;
    md.hammer = md.wall = true;
    const std::vector<double> k(4, 3.0);
    const double s = std::sin(7 * std::numbers::pi / 18);  // j = N = 4: (2j-1) pi / (2(2N+1))
    REQUIRE(std::abs(chain_lambda_max(md, k) - 4 * 3.0 / 2.0 * s * s) <= 16 * eps_d * 6);
    // No hammer, no wall: 3 free particles, a free-free chain of springs 1-2 and 2-3: lambda = 0, k/m, 3k/m.
    md.hammer = md.wall = false;
    REQUIRE(std::abs(chain_lambda_max(md, k) - 3 * 3.0 / 2.0) <= 16 * eps_d * 6);
}

TEST_CASE("the exact limit is at least the Gershgorin bound, and equals it only in the limits it is sharp for", "[property]")
{
    // Gershgorin bounds lambda_max by the largest row sum 2(k_i + k_{i+1})/m, so dt_exact >= dt_gershgorin.
    // For a long uniform fixed-fixed chain lambda_max -> 4k/m = the bound: the ratio -> 1 as N grows,
    // as 1/sin(N pi / (2(N+1))).
    ChainModel<double> md;
    md.m = 1.0;
    md.hammer = false;
    md.wall = true;
    for (const int N : {2, 10, 100, 1000}) {
        md.n = N;
        std::vector<double> k(std::size_t(N) + 1, 5.0);
        k[0] = 5.0;  // contact 0 has no body to its left without a hammer: it is not part of the chain
        const double exact = critical_step_exact(md, k), gersh = critical_step_gershgorin(md, k);
        REQUIRE(exact >= gersh);
        CAPTURE(N, exact / gersh);
        // Without the tool contact particle 1 is a free end: a free-fixed chain, lambda_max =
        // (4k/m) sin^2((2N-1) pi / (2(2N+1))).
        const double s = std::sin((2 * N - 1) * std::numbers::pi / (2.0 * (2 * N + 1)));
        REQUIRE(std::abs(exact - 2 / std::sqrt(4 * 5.0 * s * s)) <= 4 * N * eps_d * exact);
    }
    // One stiff contact k_s = 1e4 k in a soft chain: the pair it joins vibrates at lambda = 2 k_s/m + c k/m,
    // 0 <= c <= 2 (the soft springs add at most k to each row), against Gershgorin's 2 (k_s + k)/m: the
    // ratio of the steps is in [1, sqrt((2e4 + 2)/2e4)] = [1, 1 + 5e-5].
    md.n = 50;
    std::vector<double> k(51, 1.0);
    k[25] = 1e4;
    const double r = critical_step_exact(md, k) / critical_step_gershgorin(md, k);
    REQUIRE(r >= 1.0);
    REQUIRE(r <= 1 + 5e-5);
}
