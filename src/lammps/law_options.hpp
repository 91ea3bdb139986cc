#pragma once
/// \file
/// The law options and coefficients shared by the pair style `shockchain` and the wall fix
/// `shockchain/wall`: one parser of the option keywords (the scene keys `contact.*`), one builder of
/// shockchain::ContactParams from the coefficients, one check of eq. (11). Both LAMMPS styles build their
/// laws here, so a sphere-sphere contact and a sphere-wall contact with the same coefficients and R0 have
/// the same law bit for bit (the law itself is shockchain::update(), never written here).

#include "shockchain/contact/regime.hpp"
#include "shockchain/scene_law.hpp"

#include "error.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace shockchain::lammps {

/// A number in (0, inf), or [0, inf) with \p allow_zero; else a LAMMPS error naming \p what (the
/// command and the keyword), the text given and the valid range.
inline double positive_number(const char* text, const std::string& what, bool allow_zero, LAMMPS_NS::Error* error)
{
    char* end = nullptr;
    const double v = std::strtod(text, &end);
    const bool ok = end != text && *end == '\0' && std::isfinite(v) && (allow_zero ? v >= 0.0 : v > 0.0);
    if (!ok)
        error->all(FLERR, what + " = " + text + ": must be a number in " + (allow_zero ? "[0, inf)" : "(0, inf)"));
    return v;
}

/// The options of the law common to all contacts of a style (the scene keys `contact.*`).
struct LawOptions {
    YieldRule yield_rule = YieldRule::repulsive_force;
    AdhesionRadius adhesion_radius = AdhesionRadius::branch;
    ContactModel model = ContactModel::elastoplastic;
    double c2 = 1.43;
    double p0_over_sigma_y = 3.0;

    /// The parameters of a contact with these options and the coefficients of `pair_coeff` (or of the
    /// wall fix): E* of eq. (1) [Pa], the yield stress [Pa], the work of adhesion [J/m^2] (0: no
    /// adhesion) and the effective radius R0 of eq. (2) [m] (R for a flat face).
    ContactParams<double> params(double E_star, double sigma_y, double w, double R0) const
    {
        ContactParams<double> p;
        p.E_star = E_star;
        p.R0 = R0;
        p.sigma_y = sigma_y;
        p.c2 = c2;
        p.p0 = p0_over_sigma_y * sigma_y;  // p0 = 3 sigma_y (after eq. (11)), as shockchain::make_pair()
        p.w = w;
        p.adhesion = w > 0.0;
        p.model = model;
        p.yield_rule = yield_rule;
        p.adhesion_radius = adhesion_radius;
        return p;
    }

    /// Parses the option \p key with the value \p val (\p who names the command in the errors). Returns
    /// false when \p key is not a law option (the caller reports it or parses its own keywords).
    bool parse(const std::string& who, const std::string& key, const char* val, LAMMPS_NS::Error* error)
    {
        const std::string v = val;
        const auto bad = [&](const std::string& range) {
            error->all(FLERR, who + ": " + key + " = " + v + ": valid values are " + range);
        };
        if (key == "yield_rule") {
            if (v == "repulsive_force") yield_rule = YieldRule::repulsive_force;
            else if (v == "net_force") yield_rule = YieldRule::net_force;
            else bad("repulsive_force, net_force");
        } else if (key == "adhesion_radius") {
            if (v == "branch") adhesion_radius = AdhesionRadius::branch;
            else if (v == "plastic") adhesion_radius = AdhesionRadius::plastic;
            else bad("branch, plastic");
        } else if (key == "model") {
            if (v == "elastoplastic") model = ContactModel::elastoplastic;
            else if (v == "hertz") model = ContactModel::hertz;
            else if (v == "plastic_linear") model = ContactModel::plastic_linear;
            else bad("elastoplastic, hertz, plastic_linear");
        } else if (key == "c2") {
            c2 = positive_number(val, who + ": c2", false, error);
        } else if (key == "p0_over_sigma_y") {
            p0_over_sigma_y = positive_number(val, who + ": p0_over_sigma_y", false, error);
        } else {
            return false;
        }
        return true;
    }
};

/// Eq. (11): fully elastic unloading needs chi < 1 at the yield overlap (the scene check of
/// shockchain::make_setup()). Empty when it holds (or does not apply), else the reason, starting with
/// "chi = ".
inline std::string chi_violation(const ContactLaw<double>& law)
{
    if (!law.p.adhesion || law.p.model != ContactModel::elastoplastic) return {};
    const double chi = chi_max(law);
    if (chi < 1.0) return {};
    char num[200];
    std::snprintf(num, sizeof num, "chi = %.6g >= 1 at the yield overlap (eq. (11), R0 = %.6g m)", chi, law.p.R0);
    return std::string(num) + ": fully elastic unloading does not hold; valid range chi < 1 "
                              "(lower work_J_per_m2 or raise yield_stress_Pa)";
}

} // namespace shockchain::lammps
