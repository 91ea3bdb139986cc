#pragma once
/// \file
/// The fast backend's StepScan (observers.hpp) for double and long double: the inputs of the per-step
/// observers (finiteness, the largest contact force, stiffness sum and |net force|, the first particle
/// with it) in one vectorised pass over the particles, where the reference (scan_step()) takes five.
/// They are maxima, a finiteness test and a first index, which no order of evaluation changes, so the
/// scan is the reference's bit for bit; tests/fast/ checks it through whole runs and the guards' errors.

#include "shockchain/observers.hpp"

#include <cmath>
#include <type_traits>

namespace shockchain::fast {

/// The first \f$i\f$ with \f$|x_i| = m\f$, \p n - 1 if none: first_abs_max() given the maximum, searched in
/// blocks of eight that are tested in vector instructions.
template <class S> std::size_t first_abs_equal(const S* x, std::size_t n, const S& m)
{
    using std::abs;
    std::size_t i = 0;
    for (; i + 8 <= n; i += 8) {
        int hits = 0;
#pragma omp simd reduction(+ : hits)
        for (std::size_t l = 0; l < 8; ++l) hits += abs(x[i + l]) == m;
        if (hits) break;
    }
    for (; i + 1 < n; ++i)
        if (abs(x[i]) == m) return i;
    return n - 1;
}

/// scan_step() of the chain \p md in state \p st, in one pass (floating-point types: OpenMP reductions).
template <class S> StepScan<S> scan_step(const ChainModel<S>& md, const ChainState<S>& st)
{
    static_assert(std::is_floating_point_v<S>, "the reference scan_step() serves the other scalars");
    using std::abs;
    const std::size_t n = static_cast<std::size_t>(md.n);
    const S* __restrict f = st.f.data();
    const S* __restrict k = st.k_rep.data();
    const S* __restrict F = st.F.data();
    S f_max = std::max(S(0), f[n]), k_max = S(0), a_max = S(0), z = S(0);
#pragma omp simd reduction(max : f_max, k_max, a_max) reduction(+ : z)
    for (std::size_t i = 0; i < n; ++i) {
        const S kp = k[i] + k[i + 1], aF = abs(F[i]);
        f_max = f_max < f[i] ? f[i] : f_max;  // std::max(f_max, f[i]), in the form gcc vectorises
        k_max = k_max < kp ? kp : k_max;
        a_max = a_max < aF ? aF : a_max;
        z += S(0) * F[i];  // +-0 when every F_i is finite, NaN otherwise
    }
    StepScan<S> sc;
    sc.finite = z == S(0) && is_finite(st.FH) && is_finite(st.uH) && is_finite(st.vH);
    sc.k_pair_max = k_max;
    sc.f_max = f_max;
    sc.front = first_abs_equal(F, n, a_max);
    return sc;
}

} // namespace shockchain::fast
