/// \file
/// The law along a path compiled for mp50: the table of `shockchain contact` (contact_table.hpp) and
/// the replay of `shockchain audit` (audit.hpp), declared `extern template` in their headers so that
/// each scalar type is compiled once, in its own translation unit.
#include "shockchain/audit.hpp"
#include "shockchain/contact_table.hpp"

namespace shockchain {
template void check_elastic_unloading<mp50>(const ContactLaw<mp50>&);
template ContactTable<mp50> contact_table<mp50>(const ContactLaw<mp50>&, const std::vector<mp50>&,
                                            const std::vector<std::string>&);
template ContactTable<mp50> contact_table<mp50>(const Scene&, PairType, const std::vector<mp50>&,
                                            const std::vector<std::string>&);
template ContactTable<mp50> contact_table<mp50>(const Scene&, PairType, const std::vector<std::string>&);
template std::string contact_csv<mp50>(const ContactTable<mp50>&, int);
template AuditResult<mp50> audit_history<mp50>(const ContactLaw<mp50>&, const std::vector<mp50>&,
                                           const std::vector<mp50>&, const std::vector<AuditResolution>&,
                                           double, double, const std::function<std::string(std::size_t)>&);
template AuditResult<mp50> audit_history<mp50>(const Scene&, PairType, const std::vector<mp50>&,
                                           const std::vector<mp50>&, const std::vector<AuditResolution>&,
                                           double, double, const std::function<std::string(std::size_t)>&);
template AuditResult<mp50> audit_history<mp50>(const Scene&, PairType, const std::vector<HistorySample>&, double,
                                           double);
} // namespace shockchain
