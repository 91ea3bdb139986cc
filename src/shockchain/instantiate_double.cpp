/// \file
/// The run driver and the scene layer compiled for double (declared `extern template` in simulate.hpp, so
/// that each scalar type is compiled once, in its own translation unit).
#include "shockchain/events/simulate_events.hpp"
#include "shockchain/simulate.hpp"

namespace shockchain {
template RunSetup<double> make_setup<double>(const Scene&);
template RunSummary simulate<double>(BackendKind, const RunSetup<double>&, const FrameSink<double>&, const std::atomic<bool>*,
                                  const Progress&);
} // namespace shockchain
