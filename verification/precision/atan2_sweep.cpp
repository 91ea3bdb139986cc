/// \file
/// The measurement behind bounds::atan2_u (tests/support/bounds.hpp): the largest relative error of
/// unloading::theta() (the library atan2 of each scalar: glibc's for double and long double, libquadmath's
/// atan2q through Boost for float128, Boost's generic one for mp50) against atan2 at 100
/// digits of the same inputs, over N random first-quadrant points from a fixed seed: two thirds on the
/// unit circle (x = x_of_s(s), the unloading branch), one third arbitrary (x, s), each coordinate from two
/// uniform doubles. Prints the worst error in u = eps/2 and its point, per type.
/// Then the same for the square root: the library `sqrt` and sqrt_rn() (sqrt_sweep()).
/// Build and run: `ninja -C build atan2_sweep && build/verification/atan2_sweep 300000` (about a minute
/// per 10^5 points for float128 and mp50, whose 100-digit reference dominates).
#include "shockchain/contact/unloading_mesarovic_johnson_eq11_16.hpp"

#include <boost/multiprecision/cpp_bin_float.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

using namespace shockchain;
using Ref = mp::number<mp::cpp_bin_float<100>, mp::et_off>;

template <class S> void sweep(long n)
{
    std::mt19937_64 gen(12345);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    const auto draw = [&] {
        const S r = S(U(gen)) + S(U(gen)) * lit<S>("1e-17");
        return r > S(1) ? S(1) : r;
    };
    const Ref u = Ref(eps<S>()) / 2;
    double worst = 0;
    S wx = S(0), ws = S(0);
    for (long i = 0; i < n; ++i) {
        const S s = draw();
        const S x = i % 3 == 1 ? draw() : unloading::x_of_s(s);
        const Ref ex = atan2(Ref(x), Ref(s));
        if (ex == 0) continue;
        const double e = static_cast<double>(abs((Ref(unloading::theta(x, s)) - ex) / ex) / u);
        if (e > worst) {
            worst = e;
            wx = x;
            ws = s;
        }
    }
    std::printf("%-12s worst %.3f u at x = %s, s = %s (%ld points)\n", std::string(precision_name<S>()).c_str(),
                worst, Ref(wx).str(40).c_str(), Ref(ws).str(40).c_str(), n);
}

/// The library `sqrt` of \p S and sqrt_rn() against sqrt at 100 digits over \p n random arguments in [1, 4)
/// with full-precision significands: the worst error in ulp and how many are not correctly rounded
/// (error above half an ulp). The finding behind sqrt_rn()'s float128 route (glibc's sqrtf128, not Boost's
/// float128 sqrt): libquadmath's `sqrtq` is not correctly rounded.
template <class S> void sqrt_sweep(long n)
{
    std::mt19937_64 gen(4);
    std::uniform_real_distribution<double> U(1.0, 4.0);
    double worst_lib = 0, worst_rn = 0;
    long bad_lib = 0, bad_rn = 0;
    for (long i = 0; i < n; ++i) {
        const S x = S(U(gen)) + S(U(gen)) * eps<S>() * S(1e15);
        const Ref r = sqrt(Ref(x));
        int e = 0;
        using std::frexp;
        using std::sqrt;
        frexp(S(sqrt(x)), &e);
        const Ref ulp = ldexp(Ref(1), e - std::numeric_limits<S>::digits);
        const double el = static_cast<double>(abs(Ref(S(sqrt(x))) - r) / ulp);
        const double er = static_cast<double>(abs(Ref(sqrt_rn(x)) - r) / ulp);
        worst_lib = std::max(worst_lib, el);
        worst_rn = std::max(worst_rn, er);
        bad_lib += el > 0.5;
        bad_rn += er > 0.5;
    }
    std::printf("%-12s sqrt: library worst %.4f ulp, %ld of %ld not correctly rounded; sqrt_rn worst %.4f ulp, %ld\n",
                std::string(precision_name<S>()).c_str(), worst_lib, bad_lib, n, worst_rn, bad_rn);
}

int main(int argc, char** argv)
{
    const long n = argc > 1 ? std::atol(argv[1]) : 100000;
    sweep<double>(n);
    sweep<long double>(n);
    sweep<float128>(n);
    sweep<mp50>(n);
    sqrt_sweep<double>(n);
    sqrt_sweep<long double>(n);
    sqrt_sweep<float128>(n);
    sqrt_sweep<mp50>(n);
}
