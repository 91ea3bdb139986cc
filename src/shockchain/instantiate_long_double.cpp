/// \file
/// The run driver and the scene layer compiled for long double (declared `extern template` in simulate.hpp, so
/// that each scalar type is compiled once, in its own translation unit).
#include "shockchain/events/simulate_events.hpp"
#include "shockchain/simulate.hpp"

namespace shockchain {
template RunSetup<long double> make_setup<long double>(const Scene&);
template RunSummary simulate<long double>(BackendKind, const RunSetup<long double>&, const FrameSink<long double>&, const std::atomic<bool>*,
                                  const Progress&);
} // namespace shockchain
