/// \file
/// The law along a path compiled for mp50: the table of `shockchain contact` (contact_table.hpp) and
/// the replay of `shockchain audit` (audit.hpp), declared `extern template` in their headers so that
/// each scalar type is compiled once, in its own translation unit.
#include "shockchain/audit.hpp"
#include "shockchain/contact_table.hpp"

namespace shockchain {
SHOCKCHAIN_CONTACT_TABLE_TEMPLATES(, mp50)
SHOCKCHAIN_AUDIT_TEMPLATES(, mp50)
} // namespace shockchain
