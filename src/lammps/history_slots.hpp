#pragma once
/// \file
/// A ContactHistory<double> in LAMMPS's per-contact history: a fixed number of doubles per neighbour
/// pair, kept by FixNeighHistory across neighbour-list rebuilds, ghost exchange, migration and restart
/// files. Written and read field by field (never a copy of the struct's bytes), so that a change of the
/// struct's layout only changes this file, and a restart file does not depend on the compiler's padding.

#include "shockchain/contact/regime.hpp"

#include <cstddef>

namespace shockchain::lammps {

/// Doubles per contact in FixNeighHistory: regime, yielded, opened, h0, a0, h_prev.
inline constexpr int history_slots = 6;

/// Write \p c into \p slot[0 .. history_slots). The regime and the two flags are small integers, exact
/// in a double.
inline void store_history(const ContactHistory<double>& c, double* slot)
{
    slot[0] = static_cast<double>(static_cast<int>(c.regime));
    slot[1] = c.yielded ? 1.0 : 0.0;
    slot[2] = c.opened ? 1.0 : 0.0;
    slot[3] = c.h0;
    slot[4] = c.a0;
    slot[5] = c.h_prev;
}

/// Read a history written by store_history(). All zeros (a fresh slot of FixNeighHistory) read as the
/// default, virgin ContactHistory: Regime::separated is 0.
inline ContactHistory<double> load_history(const double* slot)
{
    ContactHistory<double> c;
    c.regime = static_cast<Regime>(static_cast<int>(slot[0]));
    c.yielded = slot[1] != 0.0;
    c.opened = slot[2] != 0.0;
    c.h0 = slot[3];
    c.a0 = slot[4];
    c.h_prev = slot[5];
    return c;
}

/// Whether the history says anything: a yielded contact (its \f$(h_0, a_0)\f$), or one in contact now.
/// A virgin separated contact is the default state, which FixNeighHistory need not keep.
inline bool history_worth_keeping(const ContactHistory<double>& c)
{
    return c.yielded || c.regime != Regime::separated;
}

} // namespace shockchain::lammps
