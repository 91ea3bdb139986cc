/// \file
/// The law along a path compiled for double: the table of `shockchain contact` (contact_table.hpp) and
/// the replay of `shockchain audit` (audit.hpp), declared `extern template` in their headers so that
/// each scalar type is compiled once, in its own translation unit.
#include "shockchain/audit.hpp"
#include "shockchain/contact_table.hpp"

namespace shockchain {
template void check_elastic_unloading<double>(const ContactLaw<double>&);
template ContactTable<double> contact_table<double>(const ContactLaw<double>&, const std::vector<double>&,
                                            const std::vector<std::string>&);
template ContactTable<double> contact_table<double>(const Scene&, PairType, const std::vector<double>&,
                                            const std::vector<std::string>&);
template ContactTable<double> contact_table<double>(const Scene&, PairType, const std::vector<std::string>&);
template std::string contact_csv<double>(const ContactTable<double>&, int);
template AuditResult<double> audit_history<double>(const ContactLaw<double>&, const std::vector<double>&,
                                           const std::vector<double>&, const std::vector<AuditResolution>&,
                                           double, double, const std::function<std::string(std::size_t)>&);
template AuditResult<double> audit_history<double>(const Scene&, PairType, const std::vector<double>&,
                                           const std::vector<double>&, const std::vector<AuditResolution>&,
                                           double, double, const std::function<std::string(std::size_t)>&);
template AuditResult<double> audit_history<double>(const Scene&, PairType, const std::vector<HistorySample>&, double,
                                           double);
} // namespace shockchain
