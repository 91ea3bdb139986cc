#pragma once
/// \file
/// The composed law along a prescribed overlap path, the history carried from one overlap to the next:
/// the table of `shockchain contact` (its CSV) and of the Python module's contact() (its arrays). One
/// implementation for both, so that they agree bit for bit; compiled once per scalar type
/// (src/shockchain/instantiate_path_\<scalar\>.cpp, declared `extern template` below).

#include "shockchain/contact/regime.hpp"
#include "shockchain/errors.hpp"
#include "shockchain/io.hpp"
#include "shockchain/pairs.hpp"
#include "shockchain/scene.hpp"
#include "shockchain/scene_law.hpp"

#include <array>
#include <cstddef>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

namespace shockchain {

/// The columns of a ContactTable, named with their SI units as in the CSV header of `shockchain contact`
/// and the keys of the Python module's contact() (docs/user-guide.md lists their meaning).
inline constexpr std::array<std::string_view, 10> contact_columns{
    "h_m", "F_N", "a_m", "regime", "h0_m", "a0_m", "stiffness_N_per_m", "energy_J", "work_J", "chi"};

/// The law at each overlap of a path, one entry per overlap (the columns of contact_columns).
template <class S> struct ContactTable {
    std::vector<S> h;        ///< overlap [m], compression positive
    std::vector<S> F;        ///< force [N] of update()
    std::vector<S> a;        ///< contact radius [m] of contact_radius()
    std::vector<Regime> regime;
    std::vector<S> h0, a0;   ///< plastic memory [m] after the step (0 before yield)
    std::vector<S> k;        ///< tangent stiffness [N/m] of stiffness()
    std::vector<S> energy;   ///< recoverable energy [J], ContactEnergy::recoverable()
    std::vector<S> work;     ///< path work [J] of the repulsive and adhesive forces
    std::vector<S> chi;      ///< \f$\chi\f$ of eq. (11) at the contact's \f$a_0\f$; 0 before yield
    std::size_t size() const { return h.size(); }
};

/// InputError unless every contact of \p law unloads fully elastically: with adhesion, the elastoplastic
/// law needs \f$\chi < 1\f$ (eq. (11)) at the smallest \f$a_0\f$ it can reach, the yield overlap
/// (chi_max()), for eq. (15) to hold.
template <class S> void check_elastic_unloading(const ContactLaw<S>& law)
{
    const S chi = chi_max(law);
    if (law.p.model == ContactModel::elastoplastic && law.p.adhesion && !(chi < S(1)))
        throw InputError("parameters give chi = " + fmt(chi, 6) +
                         " >= 1 (eq. (11)) at the yield overlap: the fully elastic unloading of eq. (15) does not "
                         "hold; valid range chi < 1");
}

/// \p law evaluated along the overlaps \p h [m] by update(), contact_radius(), stiffness() and energy(),
/// one ContactHistory carried along. \p h_text[i] names overlap i in errors (its decimal text; the
/// same size as \p h). NumericalError at the first non-finite force or stiffness.
template <class S>
ContactTable<S> contact_table(const ContactLaw<S>& law, const std::vector<S>& h, const std::vector<std::string>& h_text)
{
    if (h_text.size() != h.size())
        throw InputError("contact_table: " + std::to_string(h.size()) + " overlaps and " + std::to_string(h_text.size()) +
                         " names; valid range: one name per overlap");
    const std::size_t n = h.size();
    ContactTable<S> t;
    t.h = h;
    t.F.resize(n), t.a.resize(n), t.regime.resize(n), t.h0.resize(n), t.a0.resize(n), t.k.resize(n);
    t.energy.resize(n), t.work.resize(n), t.chi.resize(n);
    ContactHistory<S> hist;
    for (std::size_t i = 0; i < n; ++i) {
        t.F[i] = update(law, hist, h[i]);
        t.a[i] = contact_radius(law, hist, h[i]);
        t.k[i] = stiffness(law, hist, h[i]);
        const ContactEnergy<S> e = energy(law, hist, h[i]);
        t.energy[i] = e.recoverable();
        t.work[i] = e.work_rep + e.work_adh;
        t.chi[i] = hist.yielded ? unloading::chi(law.p.w, law.p.E_star, law.p.p0, hist.a0) : S(0);  // eq. (11)
        t.regime[i] = hist.regime;
        t.h0[i] = hist.h0;
        t.a0[i] = hist.a0;
        if (!is_finite(t.F[i]) || !is_finite(t.k[i]))
            throw NumericalError("contact law gave a non-finite value at h = " + h_text[i] + " m (regime " +
                                 std::string(regime_name(hist.regime)) + ")");
    }
    return t;
}

/// The table of `shockchain contact`: the \p type law of scene \p sc (scene_law()), checked by
/// check_elastic_unloading(), along \p h (see the overload above).
template <class S>
ContactTable<S> contact_table(const Scene& sc, PairType type, const std::vector<S>& h,
                              const std::vector<std::string>& h_text)
{
    const ContactLaw<S> law = scene_law<S>(sc, type);
    check_elastic_unloading(law);
    return contact_table(law, h, h_text);
}

/// The table of `shockchain contact` for the overlaps given as decimal texts \p h_text [m], each
/// correctly rounded to \p S (lit()).
template <class S>
ContactTable<S> contact_table(const Scene& sc, PairType type, const std::vector<std::string>& h_text)
{
    std::vector<S> h;
    h.reserve(h_text.size());
    for (const std::string& t : h_text) h.push_back(lit<S>(t.c_str()));
    return contact_table<S>(sc, type, h, h_text);
}

/// \p t as the CSV of `shockchain contact`: the header contact_columns, then one row per overlap, every
/// number in scientific notation with \p digits significant digits (fmt()); \p digits <= 0: the digits
/// that round-trip \p S (roundtrip_digits()).
template <class S> std::string contact_csv(const ContactTable<S>& t, int digits)
{
    const int d = digits > 0 ? digits : roundtrip_digits<S>();
    std::ostringstream os;
    for (std::size_t c = 0; c < contact_columns.size(); ++c) os << (c ? "," : "") << contact_columns[c];
    os << '\n';
    for (std::size_t i = 0; i < t.size(); ++i)
        os << fmt(t.h[i], d) << ',' << fmt(t.F[i], d) << ',' << fmt(t.a[i], d) << ',' << regime_name(t.regime[i]) << ','
           << fmt(t.h0[i], d) << ',' << fmt(t.a0[i], d) << ',' << fmt(t.k[i], d) << ',' << fmt(t.energy[i], d) << ','
           << fmt(t.work[i], d) << ',' << fmt(t.chi[i], d) << '\n';
    return os.str();
}

/// The explicit instantiations for the scalar type \p S, compiled once per scalar type: declared with
/// \p EXTERN = `extern` here, defined by `SHOCKCHAIN_CONTACT_TABLE_TEMPLATES(, S)` in
/// src/shockchain/instantiate_path_\<scalar\>.cpp.
#define SHOCKCHAIN_CONTACT_TABLE_TEMPLATES(EXTERN, S)                                                              \
    EXTERN template void check_elastic_unloading<S>(const ContactLaw<S>&);                                         \
    EXTERN template ContactTable<S> contact_table<S>(const ContactLaw<S>&, const std::vector<S>&,                  \
                                                     const std::vector<std::string>&);                             \
    EXTERN template ContactTable<S> contact_table<S>(const Scene&, PairType, const std::vector<S>&,               \
                                                     const std::vector<std::string>&);                             \
    EXTERN template ContactTable<S> contact_table<S>(const Scene&, PairType, const std::vector<std::string>&);     \
    EXTERN template std::string contact_csv<S>(const ContactTable<S>&, int);
SHOCKCHAIN_CONTACT_TABLE_TEMPLATES(extern, double)
SHOCKCHAIN_CONTACT_TABLE_TEMPLATES(extern, long double)
SHOCKCHAIN_CONTACT_TABLE_TEMPLATES(extern, float128)
SHOCKCHAIN_CONTACT_TABLE_TEMPLATES(extern, mp50)

} // namespace shockchain
