/// \file
/// The law along a path compiled for long double: the table of `shockchain contact`
/// (contact_table.hpp) and the replay of `shockchain audit` (audit.hpp), declared `extern template` in
/// their headers so that each scalar type is compiled once, in its own translation unit.
#include "shockchain/audit.hpp"
#include "shockchain/contact_table.hpp"

namespace shockchain {
SHOCKCHAIN_CONTACT_TABLE_TEMPLATES(, long double)
SHOCKCHAIN_AUDIT_TEMPLATES(, long double)
} // namespace shockchain
