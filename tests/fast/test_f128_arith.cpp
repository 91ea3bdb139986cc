/// \file
/// src/shockchain/fast/f128_arith.cpp: float128 addition, subtraction, multiplication and comparisons, which
/// the linker puts in place of libgcc's (SHOCKCHAIN_FAST_F128). They must give libgcc's results bit for
/// bit (tests/fast/f128_agreement.hpp): on random operands whose exponents differ by 0-3 (exact
/// alignment, cancellation), by up to 130 (the sticky bit, operands below half an ulp) and by anything;
/// on operands of equal and of opposite magnitude; and on every pair of the edge cases of rounding and
/// of the fast path's limits (zeros, subnormals, the smallest and largest normals, infinities, NaNs,
/// ties); and on products that are exact ties (odd 57-bit significands: a product of 114 bits has
/// exactly its last bit to drop), where round to nearest even decides. The fast path itself: the random sample must reach it, so the common case is not all
/// delegated to libgcc.
#include "fast/f128_agreement.hpp"

#include <catch2/catch.hpp>

#include <cstdint>
#include <random>
#include <vector>

using namespace shockchain::test;

namespace {
__extension__ typedef unsigned __int128 u128;  // GNU extension; __extension__ for -Wpedantic

__float128 from_bits(u128 b)
{
    __float128 x;
    std::memcpy(&x, &b, sizeof x);
    return x;
}

u128 make(unsigned sign, unsigned biased_exponent, u128 fraction)
{
    return (u128(sign) << 127) | (u128(biased_exponent & 0x7fff) << 112) | (fraction & ((u128(1) << 112) - 1));
}

/// Counts the pairs on which the two disagree, and reports the first few.
struct Tally {
    long bad = 0;
    void check(__float128 x, __float128 y)
    {
        const char* op = f128_disagreement(x, y);
        if (op == nullptr) return;
        if (++bad <= 5) {
            u128 a, b;
            std::memcpy(&a, &x, sizeof a);
            std::memcpy(&b, &y, sizeof b);
            UNSCOPED_INFO(op << " differs for 0x" << std::hex << static_cast<std::uint64_t>(a >> 64)
                             << static_cast<std::uint64_t>(a) << ", 0x" << static_cast<std::uint64_t>(b >> 64)
                             << static_cast<std::uint64_t>(b));
        }
    }
};
} // namespace

TEST_CASE("float128 arithmetic agrees with libgcc on random operands", "[unit]")
{
    std::mt19937_64 g(20261215);
    Tally t;
    long fast = 0;  // products of two normals with a normal product: the fast path
    const long n = 1000000;
    for (long i = 0; i < n; ++i) {
        const u128 a = (u128(g()) << 64) | g();
        u128 b = (u128(g()) << 64) | g();
        const int ea = static_cast<int>((a >> 112) & 0x7fff);
        const int spread[4] = {4, 131, 0x8000, 0};
        const int mode = static_cast<int>(i % 4);
        if (mode < 3) {  // exponent of b within the spread of a's
            const int d = static_cast<int>(g() % static_cast<unsigned>(spread[mode]));
            int eb = ea + ((g() & 1) != 0 ? d : -d);
            eb = eb < 0 ? 0 : (eb > 0x7fff ? 0x7fff : eb);
            b = make(static_cast<unsigned>(b >> 127), static_cast<unsigned>(eb), b);
        } else {  // |b| = |a| up to the last bits: cancellation, opposite or equal signs
            b = (a ^ (u128(g() & 1) << 127)) ^ (g() % 4);
        }
        t.check(from_bits(a), from_bits(b));
        const int eb = static_cast<int>((b >> 112) & 0x7fff);
        const int ep = ea + eb - 16383;
        fast += ea > 0 && ea < 0x7fff && eb > 0 && eb < 0x7fff && ep > 1 && ep < 0x7ffe;
    }
    CHECK(t.bad == 0);
    CHECK(fast > n / 10);  // the sample exercises the fast path, not only libgcc's
}

TEST_CASE("float128 arithmetic agrees with libgcc on products that are ties", "[unit]")
{
    std::mt19937_64 g(57);
    Tally t;
    long ties = 0;
    for (long i = 0; i < 200000; ++i) {
        const u128 m1 = (g() >> 7) | (u128(1) << 56) | 1, m2 = (g() >> 7) | (u128(1) << 56) | 1;  // odd, 57 bits
        const unsigned e1 = 16383 + static_cast<unsigned>(g() % 64) - 32, e2 = 16383 + static_cast<unsigned>(g() % 64) - 32;
        t.check(from_bits(make(g() & 1, e1, m1 << 56)), from_bits(make(g() & 1, e2, m2 << 56)));
        ties += ((m1 * m2) >> 113) != 0;  // 114 bits: a tie
    }
    CHECK(t.bad == 0);
    CHECK(ties > 50000);  // a good part of the sample are ties
}

TEST_CASE("float128 arithmetic agrees with libgcc on every pair of edge cases", "[unit]")
{
    const u128 one = make(0, 16383, 0), frac_all = (u128(1) << 112) - 1;
    std::vector<u128> edge = {
        0, make(1, 0, 0),                                  // +0, -0
        make(0, 0, 1), make(0, 0, frac_all), make(1, 0, 12345),  // subnormals: smallest, largest, negative
        make(0, 1, 0), make(0, 1, frac_all), make(1, 1, 1),       // smallest normals
        make(0, 0x7ffe, frac_all), make(1, 0x7ffe, frac_all), make(0, 0x7ffe, 0),  // largest
        make(0, 0x7fff, 0), make(1, 0x7fff, 0),            // infinities
        make(0, 0x7fff, u128(1) << 111), make(1, 0x7fff, 1), make(0, 0x7fff, 5),  // quiet and signalling NaNs
        one, make(1, 16383, 0), one + 1, one - 1, make(0, 16383, frac_all), make(0, 16382, frac_all),
        make(0, 16383 - 113, 0), make(0, 16383 - 113, 1), make(0, 16383 - 112, 0), make(0, 16383 - 114, 0),  // ties
        make(1, 16383 - 113, 0), make(0, 16383 - 113, frac_all), make(0, 16383 - 200, 7),
        make(0, 16383 + 56, frac_all), make(0, 16383 - 56, frac_all), make(0, 8192, 3), make(0, 8191, 3),
        make(0, 16384, u128(1) << 111), one + 3,  // 3 (1 + 3 2^-112) is a tie that rounds down to even
        make(0, 24575, 1), make(0, 8190, 1), make(0, 57, 1), make(0, 16383 + 16382, 1),  // products near the limits
    };
    Tally t;
    for (const u128 a : edge)
        for (const u128 b : edge) t.check(from_bits(a), from_bits(b));
    CHECK(t.bad == 0);
}
