#pragma once
/// \file
/// The scalar types shockchain is compiled for, and the helpers that keep every constant and every
/// math call in the scalar type (no double rounding leaks into an extended-precision run).

#include <boost/math/constants/constants.hpp>
#include <boost/multiprecision/cpp_bin_float.hpp>
#include <boost/multiprecision/float128.hpp>

#include <cmath>
#include <limits>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>

namespace shockchain {

namespace mp = boost::multiprecision;

/// IEEE binary128 through libquadmath (GNU extensions).
using float128 = mp::float128;
/// Portable 50-decimal-digit binary float, expression templates off (they only slow scalar code).
using mp50 = mp::number<mp::cpp_bin_float<50>, mp::et_off>;

/// The scalar types every solver core is instantiated and tested for.
using Scalars = std::tuple<double, long double, float128, mp50>;

/// Machine epsilon of \p S.
template <class S> S eps() { return std::numeric_limits<S>::epsilon(); }

/// A decimal constant formed in \p S from its string, never through a double literal.
template <class S> S lit(const char* decimal)
{
    if constexpr (std::is_same_v<S, double>) return std::strtod(decimal, nullptr);
    else if constexpr (std::is_same_v<S, long double>) return std::strtold(decimal, nullptr);
    else return S(decimal);
}

/// \f$\pi\f$ in \p S.
template <class S> S pi() { return boost::math::constants::pi<S>(); }

/// Name of a precision as used on the command line and in outputs.
template <class S> constexpr std::string_view precision_name()
{
    if constexpr (std::is_same_v<S, double>) return "double";
    else if constexpr (std::is_same_v<S, long double>) return "long-double";
    else if constexpr (std::is_same_v<S, float128>) return "float128";
    else if constexpr (std::is_same_v<S, mp50>) return "mp50";
    else static_assert(!sizeof(S), "unsupported scalar type");
}

/// Decimal digits needed for \p S to round-trip through text.
template <class S> constexpr int roundtrip_digits() { return std::numeric_limits<S>::max_digits10; }

/// Conversion to double for diagnostics and plotting-only quantities.
template <class S> double to_double(const S& x) { return static_cast<double>(x); }

/// True for a finite value of any supported scalar.
template <class S> bool is_finite(const S& x)
{
    using std::isfinite;
    using boost::multiprecision::isfinite;
    return isfinite(x);
}

} // namespace shockchain

/// glibc's binary128 square root (libm, GLIBC_2.26): correctly rounded, as IEEE 754 requires of sqrt.
/// Declared here because glibc's <math.h> declares it only for compilers it knows to have _Float128.
extern "C" __float128 sqrtf128(__float128) noexcept;

namespace shockchain {

/// \f$\sqrt{x}\f$ correctly rounded to nearest, for every scalar: `std::sqrt` for double and long double,
/// glibc's `sqrtf128` for float128 and Boost's `sqrt` for mp50 (both correctly rounded). Not Boost's
/// float128 `sqrt`: it calls libquadmath's `sqrtq`, which misrounds about a quarter of random arguments,
/// by up to 0.75 ulp (verification/precision/atan2_sweep.cpp counts them). tests/test_scalar.cpp holds
/// this function to correct rounding against a 100-digit reference for each scalar.
template <class S> S sqrt_rn(const S& x)
{
    if constexpr (std::is_same_v<S, float128>) {
        return float128(::sqrtf128(static_cast<__float128>(x)));
    } else {
        using std::sqrt;
        return sqrt(x);
    }
}

} // namespace shockchain
