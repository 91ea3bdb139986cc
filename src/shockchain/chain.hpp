#pragma once
/// \file
/// The one-dimensional chain of Figure 2 of \cite shoaib2011 : a rigid dynamic load (hammer + compaction
/// tool) of mass \f$M\f$, \f$N\f$ identical spheres numbered from the compaction end, a fixed steel wall at the
/// dead end; integrated by the central-difference scheme of eqs. (17)-(18).
///
/// Positions are kept as displacements from the initial configuration, in which every contact touches
/// with overlap exactly zero (absolute coordinates would leave +-1-ulp overlaps that, with adhesion,
/// snap together at t = 0). Contact \f$j\f$ (\f$0..N\f$) joins body \f$j-1\f$ and body \f$j\f$, body \f$-1\f$
/// being the hammer and body \f$N\f$ the wall: \f$h_j = u_{j-1} - u_j\f$, compression positive; the net
/// force on particle \f$i\f$ is \f$\bar F_i = f_i - f_{i+1}\f$ (positive along \f$x\f$, towards the dead end).

#include "shockchain/contact/regime.hpp"
#include "shockchain/scalar_math.hpp"
#include "shockchain/timestep_eq19.hpp"

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace shockchain {

/// When the hydraulic force acts on the hammer (docs/ambiguities.md A5).
enum class HydraulicMode : std::uint8_t { always, until_stop, never };

/// Constant data of a chain.
template <class S> struct ChainModel {
    int n = 0;                  ///< number of particles
    S m;                        ///< particle mass [kg]
    bool hammer = true;         ///< a hammer + tool body drives contact 0
    bool wall = true;           ///< a fixed wall closes contact N
    S M;                        ///< hammer + tool mass [kg]
    S P;                        ///< hydraulic force p A [N]
    HydraulicMode hydraulic = HydraulicMode::always;
    ContactLaw<S> pp, tool, wall_law;
    S dt;                       ///< time step [s]
};

/// The histories of the contacts of a chain. For double they are stored as a structure of arrays: the
/// chain kernel (detail::general_law_lanes()) runs over them with no branch and vectorises, which an array
/// of ContactHistory structs (mixed 1- and 8-byte fields) prevents. The regime, yielded and opened flags
/// of a contact share one 64-bit word (the lane width of the doubles beside it), so that the memory per
/// contact is that of the struct, 32 bytes. The other scalar types evaluate update() one contact at a
/// time and keep the array of structs (there the copies in and out of a structure of arrays cost long
/// double 10 % of its paper bench). Read a contact with operator[] (a copy), write it with set().
template <class S> class ContactHistories {
public:
    using word = std::uint64_t;
    static constexpr bool soa = std::is_same_v<S, double>;  ///< the structure of arrays (else items)
    static constexpr word regime_mask = 0xff;  ///< bits 0-7: the Regime
    static constexpr int yielded_shift = 8;     ///< bit 8: ContactHistory::yielded
    static constexpr int opened_shift = 9;      ///< bit 9: ContactHistory::opened
    static constexpr word yielded_bit = word(1) << yielded_shift;
    static constexpr word opened_bit = word(1) << opened_shift;

    std::size_t size() const { return soa ? flags.size() : items.size(); }
    void assign(std::size_t n, const ContactHistory<S>& c)
    {
        if constexpr (soa) {
            flags.assign(n, pack(c));
            h0.assign(n, c.h0);
            a0.assign(n, c.a0);
            h_prev.assign(n, c.h_prev);
        } else {
            items.assign(n, c);
        }
    }
    /// Contact \p j, a copy (const, so that an assignment to it does not compile: use set()).
    const ContactHistory<S> operator[](std::size_t j) const
    {
        if constexpr (soa) {
            const word w = flags[j];
            return ContactHistory<S>{static_cast<Regime>(w & regime_mask), (w & yielded_bit) != 0,
                                     (w & opened_bit) != 0, h0[j], a0[j], h_prev[j]};
        } else {
            return items[j];
        }
    }
    void set(std::size_t j, const ContactHistory<S>& c)
    {
        if constexpr (soa) {
            flags[j] = pack(c);
            h0[j] = c.h0;
            a0[j] = c.a0;
            h_prev[j] = c.h_prev;
        } else {
            items[j] = c;
        }
    }
    /// update() on contact \p j: the force at overlap \p h, the history advanced.
    template <bool WithStiffness> S update(std::size_t j, const ContactLaw<S>& law, const S& h, S* k_rep)
    {
        if constexpr (soa) {
            ContactHistory<S> c = (*this)[j];
            const S F = shockchain::update<WithStiffness>(law, c, h, k_rep);
            set(j, c);
            return F;
        } else {
            return shockchain::update<WithStiffness>(law, items[j], h, k_rep);
        }
    }

    // The structure of arrays (double only).
    std::vector<word> flags;  ///< regime, yielded, opened (the masks above)
    std::vector<S> h0;        ///< ContactHistory::h0 [m]
    std::vector<S> a0;        ///< ContactHistory::a0 [m]
    std::vector<S> h_prev;    ///< ContactHistory::h_prev [m]
    // The array of structs (the other types).
    std::vector<ContactHistory<S>> items;  ///< per contact

private:
    static word pack(const ContactHistory<S>& c)
    {
        return static_cast<word>(c.regime) | (word(c.yielded) << yielded_shift) | (word(c.opened) << opened_shift);
    }
};

/// State of a chain at a full time step.
template <class S> struct ChainState {
    std::vector<S> u, v, F;                 ///< particle displacement [m], velocity [m/s], net force [N]
    S uH = S(0), vH = S(0), FH = S(0);      ///< hammer displacement, velocity, net force
    ContactHistories<S> hist;               ///< per contact, 0..N
    std::vector<S> f;                       ///< contact force [N], 0..N
    std::vector<S> k_rep;                   ///< repulsive contact stiffness [N/m] (stability monitor), 0..N
    bool hydraulic_on = true;
    long long step = 0;
};

/// Overlap of contact \p j [m]: with the centre distance \f$I_{12}\f$ of eq. (12),
/// \f$h = R_1 + R_2 - I_{12}\f$ (eq. (13) on the unloading branch). In displacements from the touching
/// initial configuration this is \f$h_j = u_{j-1} - u_j\f$ exactly, with no absolute coordinates.
template <class S> S overlap(const ChainModel<S>& md, const ChainState<S>& st, int j)
{
    if (j == 0) return md.hammer ? st.uH - st.u[0] : S(0);
    if (j == md.n) return md.wall ? st.u[static_cast<std::size_t>(md.n - 1)] : S(0);
    return st.u[static_cast<std::size_t>(j - 1)] - st.u[static_cast<std::size_t>(j)];
}

/// Law of contact \p j.
template <class S> const ContactLaw<S>& law_of(const ChainModel<S>& md, int j)
{
    return j == 0 ? md.tool : (j == md.n ? md.wall_law : md.pp);
}

/// Whether contact \p j exists in this chain.
template <class S> bool contact_active(const ChainModel<S>& md, int j)
{
    return (j > 0 && j < md.n) || (j == 0 && md.hammer) || (j == md.n && md.wall);
}

/// "Model only what a scene needs": whether the particle contacts take the Hertz fast path. A Hertz-only chain without adhesion takes a branch-free loop over
/// the particle contacts (no history, no regime bookkeeping; it vectorises); its arithmetic is that of
/// update() for ContactModel::hertz, so both give bitwise identical forces. The regime labels of those
/// contacts are refreshed by refresh_regimes() before they are written out.
template <class S> bool hertz_fast_path(const ChainModel<S>& md)
{
    return md.pp.p.model == ContactModel::hertz && !md.pp.p.adhesion;
}

/// Set the regime labels that the Hertz fast path does not maintain.
template <class S> void refresh_regimes(const ChainModel<S>& md, ChainState<S>& st)
{
    if (!hertz_fast_path(md)) return;
    for (std::size_t j = 1; j < static_cast<std::size_t>(md.n); ++j) {
        const S h = st.u[j - 1] - st.u[j];
        ContactHistory<S> c = st.hist[j];
        c.regime = h > S(0) ? Regime::elastic : Regime::separated;
        c.h_prev = h;
        st.hist.set(j, c);
    }
}

namespace detail {
/// Doubles per vector register of the target: the width in which g++ vectorises general_law_lanes() (a
/// guess for another compiler; any value gives the same bits: in_vectors()).
#if defined(__AVX512F__)
inline constexpr std::size_t simd_doubles = 8;
#elif defined(__AVX__)
inline constexpr std::size_t simd_doubles = 4;
#else
inline constexpr std::size_t simd_doubles = 1;
#endif

/// \p lanes on \f$[b, e)\f$ as whole vectors of simd_doubles contacts, with no scalar remainder: first on the
/// last vector's worth \f$[e - W, e)\f$, then on the contacts that fill whole vectors from \f$b\f$, so that
/// up to \f$W - 1\f$ contacts are evaluated twice (a block shorter than \f$W\f$ takes one call). For an
/// idempotent \p lanes (general_law_lanes(): a second call at the same overlaps writes what the first
/// wrote) that changes no bit. The short call first: its latency then overlaps the long one
/// (1.05x against 1.03x the other way round on the paper bench, 9 interleaved rounds). Returns the OR of
/// the calls' results.
template <class Lanes> auto in_vectors(std::size_t b, std::size_t e, Lanes&& lanes)
{
    constexpr std::size_t W = simd_doubles;
    const std::size_t full = e - (e - b) % W;
    if (full == e || e - b < W) return lanes(b, e);
    const auto last = lanes(e - W, e);
    return last | lanes(b, full);
}

/// The virgin elastic branch of update() (eq. (3) by detail::elastic_force())
/// on the contacts \f$j \in [b, e)\f$, with no branch: general_law_block() takes it for a block in which
/// no contact has yielded or yields now (block_all_virgin()), and for every block of the Hertz model with
/// adhesion. Out of line, as general_law_lanes(). It keeps the loop's scalar remainder: through
/// in_vectors() the Hertz rows h100g and h100a took 1.08-1.09x the time (7 interleaved rounds), the remainder
/// of this short chain of latencies being cheaper than a second call.
template <bool Monitor, bool Adhesion, class S>
[[gnu::noinline]] void elastic_lanes(const ContactLaw<S>& pp, const S* __restrict u, S* __restrict f, S* __restrict kr,
                                     std::uint64_t* __restrict fl, S* __restrict HP, std::size_t b, std::size_t e)
{
    using H = ContactHistories<S>;
    using word = typename H::word;
    const S c = pp.hertz_c, A = pp.A, beta_R0 = pp.beta_el_R0, E_star = pp.p.E_star, R0 = pp.p.R0;
    constexpr word w_sep = static_cast<word>(Regime::separated), w_el = static_cast<word>(Regime::elastic);
    for (std::size_t j = b; j < e; ++j) {
        const S h = u[j - 1] - u[j];
        const bool loaded = positive(h);
        S F = hertz_force_c(c, h);
        if constexpr (Adhesion) F += adhesion::force(A, hertz::contact_radius(beta_R0, h));
        f[j] = loaded ? F : S(0);
        if constexpr (Monitor) kr[j] = loaded ? hertz::stiffness(E_star, R0, h) : S(0);
        fl[j] = (fl[j] & ~H::regime_mask) | (loaded ? w_el : w_sep);
        HP[j] = h;
    }
}

/// Whether every contact of \f$[b, e)\f$ is on the virgin branch of update() at the current
/// overlaps: none has yielded, and \f$h \le 0\f$ or \f$h < h_y\f$ for each.
template <class S>
bool block_all_virgin(const ContactLaw<S>& pp, const S* __restrict u, const std::uint64_t* __restrict fl, std::size_t b,
                      std::size_t e)
{
    std::uint64_t yielded = 0, virgin = 1;
    for (std::size_t j = b; j < e; ++j) yielded |= fl[j] & ContactHistories<S>::yielded_bit;
    if (yielded != 0) return false;
    for (std::size_t j = b; j < e; ++j) {
        const S h = u[j - 1] - u[j];
        const bool not_loaded = le(h, S(0)), below_yield = lt(h, pp.h_y);
        virgin &= std::uint64_t(not_loaded || below_yield);
    }
    return virgin != 0;
}

/// Pass 1 of general_law_block() on the contacts \f$j \in [b, e)\f$ (\f$e - b \le 256\f$): \p mark[j - b] is 1
/// for a virgin elastic contact, 2 for eq. (15) in its series, 0 otherwise; returns the OR of the marks.
/// Out of line: inlined into the block loop, g++ 12 no longer vectorises it (it threads the branches).
///
/// Idempotent: a second call on the same contacts at the same finite overlaps writes the bits of the first
/// (tests/chain/test_chain_kernel.cpp). After the first, \f$h_{prev} = h\f$, so the labels keep theirs (a
/// plastic label falls to unloading only below \f$h_0\f$, and \f$h_0 = h\f$ on the plastic branch); a contact
/// that yielded stays on the plastic branch (\f$h \ge h_0 = h\f$) with the same \f$a_0\f$ (eq. (9) of the same
/// \f$h\f$); one on eq. (15) or open has \f$(h_0, a_0)\f$ unchanged, so the same \f$s\f$; a virgin one stays virgin;
/// and the yielded and opened bits are only ever set. in_vectors() relies on it.
template <bool Monitor, bool Adhesion, class S>
[[gnu::noinline]] std::uint64_t general_law_lanes(const ContactLaw<S>& pp, const S* __restrict u, S* __restrict f,
                                                  S* __restrict kr, std::uint64_t* __restrict fl, S* __restrict H0,
                                                  S* __restrict A0, S* __restrict HP, std::size_t b, std::size_t e,
                                                  std::uint64_t* __restrict mark)
{
    using H = ContactHistories<S>;
    using word = typename H::word;
    const S h_y = pp.h_y, two_c2_R0 = pp.two_c2_R0, k_pl = pp.k, A = pp.A, dpa = pp.delta_per_a0, p0 = pp.p.p0;
    const S E_star = pp.p.E_star, sixteenth = S(1) / S(16);  // closed_form(x): x^2 >= 1/16
    constexpr word w_sep = static_cast<word>(Regime::separated), w_el = static_cast<word>(Regime::elastic),
                   w_pl = static_cast<word>(Regime::plastic), w_un = static_cast<word>(Regime::unloading),
                   w_re = static_cast<word>(Regime::reloading), w_op = static_cast<word>(Regime::open);
    word any = 0;
    // & and | of bools, not && and ||: the loop has no branch. (g++ 12 vectorises it in this form; in a
    // variant with all the comparisons named first it found control flow again. clang warns about the
    // form, hence the pragma.)
#ifdef __clang__
#pragma clang diagnostic push
#pragma clang diagnostic ignored "-Wbitwise-instead-of-logical"
#endif
    for (std::size_t j = b; j < e; ++j) {
        const S h = u[j - 1] - u[j];
        const word w = fl[j], r = w & H::regime_mask;
        const bool yielded = (w & H::yielded_bit) != 0;
        const S h0 = H0[j], a0 = A0[j], h_prev = HP[j];
        // update(): virgin below h_y, plastic when yielding now or at or beyond h0, else eq. (15).
        const bool virgin = (!yielded) & (le(h, S(0)) | lt(h, h_y));
        const bool plastic = (!virgin) & ((!yielded) | ge(h, h0));
        const bool between = (!virgin) & (!plastic);
        // s, and x = a/a0 (eqs. (13)-(14)) of eq. (15); a0 by eq. (9) of the plastic branch. One root.
        const S s = (h0 - h) / (dpa * a0);
        const S q = sqrt_rn(plastic ? two_c2_R0 * h : (S(1) - s) * (S(1) + s));
        const S a = plastic ? q : a0 * q;  // the contact radius of the branch
        S F_pl = k_pl * h, F_un = unloading::force_repulsive_closed(p0, a0, q, s);
        if constexpr (Adhesion) {
            const S F_ad = adhesion::force(A, a);
            F_pl += F_ad;
            F_un += F_ad;
        }
        const bool opens = between & ge(s, S(1));                             // update(): open
        const bool series = between & (!ge(s, S(1))) & lt(q * q, sixteenth);  // !closed_form(x)
        const bool elastic = virgin & positive(h);
        // The labels of update().
        const word same = r == w_pl ? w_un : r;
        const word rose = (gt(h, h_prev) | (r == w_op)) ? w_re : same;
        const word label = lt(h, h_prev) ? w_un : rose;
        word regime = plastic ? w_pl : label;
        regime = opens ? w_op : regime;
        regime = virgin ? (elastic ? w_el : w_sep) : regime;
        fl[j] = regime | (w & (H::yielded_bit | H::opened_bit)) | (word(!virgin) << H::yielded_shift) |
                (word(opens) << H::opened_shift);
        H0[j] = plastic ? h : h0;
        A0[j] = plastic ? q : a0;
        HP[j] = h;
        const bool no_force = virgin | opens;
        f[j] = no_force ? S(0) : (plastic ? F_pl : F_un);
        if constexpr (Monitor) kr[j] = no_force ? S(0) : unloading::stiffness_repulsive(E_star, a);
        const word m = word(elastic) | (word(series) << 1);
        mark[j - b] = m;
        any |= m;
    }
#ifdef __clang__
#pragma clang diagnostic pop
#endif
    return any;
}

/// The particle contacts \f$j \in [lo, hi)\f$ of the general law (not the Hertz fast path), in blocks of
/// 256; see particle_contact_forces(). For the elastoplastic model, each block takes two passes:
/// 1. general_law_lanes(): one loop over its contacts with no branch, which g++ vectorises for double
///    (AVX-512 here; AVX2 with -fno-trapping-math, set by CMakeLists.txt for AVX targets). Every contact
///    evaluates the operations of update() on the plastic branch and on the branch of eq. (15), sharing
///    their square roots (the argument of the first is \f$2c^2R_0h\f$, eq. (9), or \f$(1-s)(1+s)\f$,
///    eqs. (13)-(14); that of the second the contact radius \f$a_0\f$ or \f$a_0x\f$ of
///    the adhesion term), and selects the result of its branch: the force, the stiffness, the regime
///    label, \f$h_0\f$, \f$a_0\f$, and opened at \f$s \ge 1\f$ (the branches of update()). A contact that
///    needs more is marked;
/// 2. the marked ones, if any: the virgin elastic branch (eq. (3), detail::elastic_force()) and eq. (15)
///    where its bracket takes the series (unloading::force()), one contact at a time.
///
/// Pass 1 runs in whole vectors with no scalar remainder (in_vectors(): at N = 100, 3 of 99 contacts took
/// the remainder; 1.05x on the paper bench, docs/PERFORMANCE.md).
///
/// A block in which no contact has yielded or yields now (block_all_virgin()) takes elastic_lanes()
/// instead, the virgin branch alone, and so does every block of the Hertz model with adhesion.
/// The operations of update() on the same values, so the same bits (tests/chain/test_chain_kernel.cpp).
/// The linear plastic model, and the scalar types other than double (whose histories are an array of
/// structs, ContactHistories), call update() per contact.
template <bool Monitor, bool Adhesion, class S>
void general_law_block(const ContactLaw<S>& pp, ChainState<S>& st, std::size_t lo, std::size_t hi)
{
    ContactHistories<S>& H = st.hist;
    const bool elastoplastic = pp.p.model == ContactModel::elastoplastic;
    if (!ContactHistories<S>::soa || (!elastoplastic && pp.p.model != ContactModel::hertz)) {
        for (std::size_t j = lo; j < hi; ++j)
            st.f[j] = H.template update<Monitor>(j, pp, st.u[j - 1] - st.u[j], &st.k_rep[j]);
        return;
    }
    if constexpr (ContactHistories<S>::soa) {
        constexpr std::size_t block = 256;
        std::uint64_t mark[block];
        for (std::size_t b = lo; b < hi; b += block) {
            const std::size_t e = std::min(hi, b + block);
            if (!elastoplastic || block_all_virgin(pp, st.u.data(), H.flags.data(), b, e)) {
                elastic_lanes<Monitor, Adhesion>(pp, st.u.data(), st.f.data(), st.k_rep.data(), H.flags.data(),
                                                 H.h_prev.data(), b, e);
                continue;
            }
            const auto lanes = [&](std::size_t from, std::size_t to) {
                return general_law_lanes<Monitor, Adhesion>(pp, st.u.data(), st.f.data(), st.k_rep.data(),
                                                            H.flags.data(), H.h0.data(), H.a0.data(), H.h_prev.data(),
                                                            from, to, mark + (from - b));
            };
            if (in_vectors(b, e, lanes) == 0) continue;
            for (std::size_t j = b; j < e; ++j) {
                if (mark[j - b] == 0) continue;
                const S h = H.h_prev[j];
                if (mark[j - b] == 1) {
                    st.f[j] = elastic_force(pp, h);
                    if constexpr (Monitor) st.k_rep[j] = hertz::stiffness(pp.p.E_star, pp.p.R0, h);
                } else {
                    const S a0 = H.a0[j], s = (H.h0[j] - h) / (pp.delta_per_a0 * a0);
                    st.f[j] = unloading::force(pp.p.p0, a0, pp.A, unloading::x_of_s(s), s);
                }
            }
        }
    }
}

/// Forces of the particle contacts \f$j \in [lo, hi)\f$, \f$1 \le lo\f$, \f$hi \le N\f$ (eq. (3) on the Hertz fast
/// path, update() otherwise), with \p Monitor also their repulsive stiffness.
template <bool Monitor, class S>
void particle_contact_forces(const ChainModel<S>& md, ChainState<S>& st, std::size_t lo, std::size_t hi)
{
    const ContactLaw<S>& pp = md.pp;
    if (hertz_fast_path(md)) {
        const S c = pp.hertz_c;
        const S two_E = S(2) * pp.p.E_star, R0 = pp.p.R0;
        S* __restrict f = st.f.data();
        const S* __restrict u = st.u.data();
        for (std::size_t j = lo; j < hi; ++j) {
            const S h = u[j - 1] - u[j];
            const S hp = h > S(0) ? h : S(0);
            f[j] = detail::hertz_force_c(c, hp);
            if constexpr (Monitor) st.k_rep[j] = two_E * sqrt_rn(R0 * hp);  // hertz::stiffness
        }
    } else {
        // update() for a block of contacts at a time, in one loop without branches that vectorises for
        // double (general_law_block), then the few contacts on the virgin elastic branch or the series of
        // eq. (15). The same operations on the same values as update(), so the same bits
        // (tests/chain/test_chain_kernel.cpp). Only where it vectorises: long double, float128 and mp50 call
        // update() per contact (for them an earlier block kernel made no measurable difference, the time
        // being in their arithmetic: 0.90-0.97x for long double, 0.94-1.00x for float128, 1.01-1.07x for
        // mp50, in two sets of 5 interleaved runs of 2e4 paper steps).
        if constexpr (std::is_same_v<S, double>) {
            if (pp.p.adhesion) general_law_block<Monitor, true>(pp, st, lo, hi);
            else general_law_block<Monitor, false>(pp, st, lo, hi);
        } else {
            for (std::size_t j = lo; j < hi; ++j)
                st.f[j] = st.hist.template update<Monitor>(j, pp, st.u[j - 1] - st.u[j], &st.k_rep[j]);
        }
    }
}

/// Force of the tool contact (contact 0) and the hammer's net force: hydraulic force minus it.
template <bool Monitor, class S> void tool_force(const ChainModel<S>& md, ChainState<S>& st)
{
    st.f[0] = md.hammer ? st.hist.template update<Monitor>(0, md.tool, st.uH - st.u[0], &st.k_rep[0]) : S(0);
    st.FH = (st.hydraulic_on ? md.P : S(0)) - st.f[0];
}

/// Force of the wall contact (contact N).
template <bool Monitor, class S> void wall_force(const ChainModel<S>& md, ChainState<S>& st)
{
    const std::size_t n = static_cast<std::size_t>(md.n);
    st.f[n] = md.wall ? st.hist.template update<Monitor>(n, md.wall_law, st.u[n - 1], &st.k_rep[n]) : S(0);
}

/// Net forces \f$\bar F_i = f_i - f_{i+1}\f$ of the particles \f$i \in [lo, hi)\f$.
template <class S> void net_forces(ChainState<S>& st, std::size_t lo, std::size_t hi)
{
    S* __restrict F = st.F.data();
    const S* __restrict f = st.f.data();
    for (std::size_t i = lo; i < hi; ++i) F[i] = f[i] - f[i + 1];
}
} // namespace detail

/// Contact forces at the current displacements, then the net forces. With \p Monitor, also the
/// repulsive stiffness of every contact.
template <bool Monitor, class S> void compute_forces(const ChainModel<S>& md, ChainState<S>& st)
{
    const std::size_t n = static_cast<std::size_t>(md.n);
    detail::particle_contact_forces<Monitor>(md, st, 1, n);
    detail::tool_force<Monitor>(md, st);
    detail::wall_force<Monitor>(md, st);
    detail::net_forces(st, 0, n);
}

/// Initial state: every body at rest at zero displacement with the given velocities, forces evaluated.
template <class S> ChainState<S> initial_state(const ChainModel<S>& md, const S& v_hammer, const S& v_first)
{
    ChainState<S> st;
    const std::size_t n = static_cast<std::size_t>(md.n);
    st.u.assign(n, S(0));
    st.v.assign(n, S(0));
    st.F.assign(n, S(0));
    st.hist.assign(n + 1, ContactHistory<S>{});
    st.f.assign(n + 1, S(0));
    st.k_rep.assign(n + 1, S(0));
    st.v[0] = v_first;
    st.vH = md.hammer ? v_hammer : S(0);
    st.hydraulic_on = md.hammer && md.hydraulic != HydraulicMode::never;
    compute_forces<true>(md, st);
    return st;
}

/// One step of the central-difference scheme, eqs. (17)-(18), in velocity-Verlet form:
/// \f[ v_i^{(t+\Delta t/2)} = v_i^{(t)} + \frac{\bar F_i^{(t)}}{m_i}\frac{\Delta t}{2}, \qquad
///     x_i^{(t+\Delta t)} = x_i^{(t)} + v_i^{(t+\Delta t/2)}\,\Delta t \quad (18), \qquad
///     v_i^{(t+\Delta t)} = v_i^{(t+\Delta t/2)} + \frac{\bar F_i^{(t+\Delta t)}}{m_i}\frac{\Delta t}{2} \quad (17) \f]
/// \p probe(st) is called twice with the half-step velocities in st.v: after the drift with the old
/// forces in st.F, and after the force evaluation with the new ones (the discrete energy identity needs
/// both); pass a no-op lambda otherwise, and it compiles away.
template <bool Monitor, class S, class Probe> void verlet_step(const ChainModel<S>& md, ChainState<S>& st, Probe&& probe)
{
    const std::size_t n = static_cast<std::size_t>(md.n);
    const S half_dt = md.dt / S(2);
    const S kick = half_dt / md.m;
    for (std::size_t i = 0; i < n; ++i) {
        st.v[i] += st.F[i] * kick;
        st.u[i] += st.v[i] * md.dt;
    }
    if (md.hammer) {
        st.vH += st.FH * half_dt / md.M;
        st.uH += st.vH * md.dt;
    }
    probe(st);
    compute_forces<Monitor>(md, st);
    probe(st);
    for (std::size_t i = 0; i < n; ++i) st.v[i] += st.F[i] * kick;
    if (md.hammer) st.vH += st.FH * half_dt / md.M;
    ++st.step;
}

/// Tiling of advance(): \p width particles per tile and \p steps time steps per sweep
/// (width > 2 steps); the defaults keep a tile of the Hertz chain (4 arrays of 8 bytes) in L2.
struct AdvanceTiling {
    std::size_t width = 4096;
    long long steps = 32;
};

/// \p steps steps of verlet_step() without monitor or probe, with the same arithmetic in the same order
/// for every particle and contact, so the state after it is bitwise that of \p steps calls of
/// verlet_step<false>() (tested). Two rearrangements make it faster, neither changes an operation:
/// - the closing half kick (17) of one step and the opening half kick of the next are done in one loop
///   (as two separate additions, \f$v \leftarrow (v + \bar F\,\Delta t/2m) + \bar F\,\Delta t/2m\f$);
/// - time skewing: step \f$t\f$ of a sweep runs on particles \f$[p - 2t, p + w - 2t)\f$ of tile \f$p\f$. Step \f$t\f$ at
///   particle \f$i\f$ reads \f$\bar F_i\f$ of step \f$t-1\f$, which step \f$t-1\f$ has finished once it has passed
///   \f$i + 1\f$, and \f$u_{i-1}\f$, \f$f_{i-1}\f$ of its own step, which step \f$t+1\f$ overwrites only after passing
///   \f$i - 1\f$. A lag of 1 per step would meet both; 2 leaves a margin (tests/chain/test_chain_advance.cpp
///   fails without the lag). A sweep of \p tiling.steps steps then streams the chain through memory once, not once per
///   step, which keeps the throughput per particle flat up to \f$N = 10^6\f$.
/// The caller makes no change to the state between the steps (shockchain run switches the hydraulic
/// force and samples diagnostics per step, so it uses verlet_step()).
template <class S> void advance(const ChainModel<S>& md, ChainState<S>& st, long long steps, AdvanceTiling tiling = {})
{
    if (steps <= 0) return;
    if (tiling.width <= static_cast<std::size_t>(2 * tiling.steps))
        throw std::invalid_argument("advance: the tile width must exceed twice the steps per sweep");
    const std::size_t n = static_cast<std::size_t>(md.n);
    const S half_dt = md.dt / S(2);
    const S kick = half_dt / md.m;
    // One step on particles [lo, hi): kicks and drift, the forces the new positions complete, and the
    // net forces whose two contacts are both known (F_i needs f_{i+1}: contact hi is done by the next tile).
    const auto sweep_part = [&](std::size_t lo, std::size_t hi, bool first) {
        if (lo == 0 && md.hammer) {
            if (!first) st.vH += st.FH * half_dt / md.M;
            st.vH += st.FH * half_dt / md.M;
            st.uH += st.vH * md.dt;
        }
        S* __restrict u = st.u.data();
        S* __restrict v = st.v.data();
        const S* __restrict F = st.F.data();
        if (first) {
            for (std::size_t i = lo; i < hi; ++i) {
                v[i] += F[i] * kick;
                u[i] += v[i] * md.dt;
            }
        } else {
            for (std::size_t i = lo; i < hi; ++i) {
                S vi = v[i] + F[i] * kick;
                vi += F[i] * kick;
                v[i] = vi;
                u[i] += vi * md.dt;
            }
        }
        detail::particle_contact_forces<false>(md, st, std::max<std::size_t>(lo, 1), hi);
        if (lo == 0) detail::tool_force<false>(md, st);
        if (hi == n) detail::wall_force<false>(md, st);
        detail::net_forces(st, lo == 0 ? 0 : lo - 1, hi == n ? n : hi - 1);
    };
    const std::size_t w = tiling.width;
    for (long long k0 = 0; k0 < steps; k0 += tiling.steps) {
        const long long nt = std::min(tiling.steps, steps - k0);
        const std::size_t reach = n + static_cast<std::size_t>(2 * (nt - 1));  // the last step's window must pass n
        for (std::size_t p = 0; p < reach; p += w) {
            for (long long t = 0; t < nt; ++t) {
                const std::size_t lag = static_cast<std::size_t>(2 * t);
                const std::size_t lo = p > lag ? p - lag : 0;
                const std::size_t hi = std::min(n, p + w > lag ? p + w - lag : 0);
                if (lo < hi) sweep_part(lo, hi, k0 + t == 0);
            }
        }
    }
    for (std::size_t i = 0; i < n; ++i) st.v[i] += st.F[i] * kick;
    if (md.hammer) st.vH += st.FH * half_dt / md.M;
    st.step += steps;
}

} // namespace shockchain
