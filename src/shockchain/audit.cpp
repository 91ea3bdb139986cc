/// \file
/// The parts of the audit rule (src/shockchain/audit.hpp) that do not depend on the scalar type.
#include "shockchain/audit.hpp"

#include <cmath>

namespace shockchain {

AuditResolution audit_resolution(const HistorySample& s)
{
    return {half_last_digit(s.h_text), std::stod(s.h_scale), half_last_digit(s.F_text), std::stod(s.F_scale)};
}

void check_audit_bounds(double tolerance, double floor)
{
    if (!(tolerance > 0) || !std::isfinite(tolerance))
        throw UsageError("--tolerance " + std::to_string(tolerance) + ": valid range (0, inf)");
    if (!(floor >= 0) || !(floor < 1)) throw UsageError("--floor " + std::to_string(floor) + ": valid range [0, 1)");
}

} // namespace shockchain
