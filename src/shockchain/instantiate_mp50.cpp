/// \file
/// The run driver and the scene layer compiled for mp50 (declared `extern template` in simulate.hpp, so
/// that each scalar type is compiled once, in its own translation unit).
#include "shockchain/events/simulate_events.hpp"
#include "shockchain/simulate.hpp"

namespace shockchain {
template RunSetup<mp50> make_setup<mp50>(const Scene&);
template RunSummary simulate<mp50>(BackendKind, const RunSetup<mp50>&, const FrameSink<mp50>&, const std::atomic<bool>*,
                                  const Progress&);
} // namespace shockchain
