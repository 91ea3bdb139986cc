/// \file
/// The law along a path compiled for long double: the table of `shockchain contact` (contact_table.hpp) and
/// the replay of `shockchain audit` (audit.hpp), declared `extern template` in their headers so that
/// each scalar type is compiled once, in its own translation unit.
#include "shockchain/audit.hpp"
#include "shockchain/contact_table.hpp"

namespace shockchain {
template void check_elastic_unloading<long double>(const ContactLaw<long double>&);
template ContactTable<long double> contact_table<long double>(const ContactLaw<long double>&, const std::vector<long double>&,
                                            const std::vector<std::string>&);
template ContactTable<long double> contact_table<long double>(const Scene&, PairType, const std::vector<long double>&,
                                            const std::vector<std::string>&);
template ContactTable<long double> contact_table<long double>(const Scene&, PairType, const std::vector<std::string>&);
template std::string contact_csv<long double>(const ContactTable<long double>&, int);
template AuditResult<long double> audit_history<long double>(const ContactLaw<long double>&, const std::vector<long double>&,
                                           const std::vector<long double>&, const std::vector<AuditResolution>&,
                                           double, double, const std::function<std::string(std::size_t)>&);
template AuditResult<long double> audit_history<long double>(const Scene&, PairType, const std::vector<long double>&,
                                           const std::vector<long double>&, const std::vector<AuditResolution>&,
                                           double, double, const std::function<std::string(std::size_t)>&);
template AuditResult<long double> audit_history<long double>(const Scene&, PairType, const std::vector<HistorySample>&, double,
                                           double);
} // namespace shockchain
