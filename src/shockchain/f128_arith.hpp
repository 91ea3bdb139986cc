#pragma once
/// \file
/// IEEE binary128 arithmetic on `__float128` with libgcc's results bit for bit, faster on the common
/// case (src/shockchain/f128_arith.cpp). With SHOCKCHAIN_FAST_F128 (the default) the linker sends the
/// compilers' calls of `__addtf3`, `__subtf3`, `__multf3` and the comparisons here, so every float128
/// operation of our code goes through these functions; they are declared here for the tests.

namespace shockchain::f128_arith {

/// \f$\mathrm{RN}(x + y)\f$ as IEEE 754 (libgcc's `__addtf3` outside the fast path).
__float128 add(__float128 x, __float128 y);
/// \f$\mathrm{RN}(x - y)\f$ as IEEE 754 (libgcc's `__subtf3` outside the fast path).
__float128 sub(__float128 x, __float128 y);
/// \f$\mathrm{RN}(xy)\f$ as IEEE 754 (libgcc's `__multf3` outside the fast path).
__float128 mul(__float128 x, __float128 y);
/// The sign of \f$x - y\f$ (-1, 0, 1; \f$+0 = -0\f$), or \p unordered if either is a NaN.
int cmp(__float128 x, __float128 y, int unordered);

} // namespace shockchain::f128_arith
