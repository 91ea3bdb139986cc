/// \file
/// The law along a path compiled for float128: the table of `shockchain contact` (contact_table.hpp) and
/// the replay of `shockchain audit` (audit.hpp), declared `extern template` in their headers so that
/// each scalar type is compiled once, in its own translation unit.
#include "shockchain/audit.hpp"
#include "shockchain/contact_table.hpp"

namespace shockchain {
template void check_elastic_unloading<float128>(const ContactLaw<float128>&);
template ContactTable<float128> contact_table<float128>(const ContactLaw<float128>&, const std::vector<float128>&,
                                            const std::vector<std::string>&);
template ContactTable<float128> contact_table<float128>(const Scene&, PairType, const std::vector<float128>&,
                                            const std::vector<std::string>&);
template ContactTable<float128> contact_table<float128>(const Scene&, PairType, const std::vector<std::string>&);
template std::string contact_csv<float128>(const ContactTable<float128>&, int);
template AuditResult<float128> audit_history<float128>(const ContactLaw<float128>&, const std::vector<float128>&,
                                           const std::vector<float128>&, const std::vector<AuditResolution>&,
                                           double, double, const std::function<std::string(std::size_t)>&);
template AuditResult<float128> audit_history<float128>(const Scene&, PairType, const std::vector<float128>&,
                                           const std::vector<float128>&, const std::vector<AuditResolution>&,
                                           double, double, const std::function<std::string(std::size_t)>&);
template AuditResult<float128> audit_history<float128>(const Scene&, PairType, const std::vector<HistorySample>&, double,
                                           double);
} // namespace shockchain
