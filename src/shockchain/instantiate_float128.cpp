/// \file
/// The run driver and the scene layer compiled for float128 (declared `extern template` in simulate.hpp, so
/// that each scalar type is compiled once, in its own translation unit).
#include "shockchain/events/simulate_events.hpp"
#include "shockchain/simulate.hpp"

namespace shockchain {
template RunSetup<float128> make_setup<float128>(const Scene&);
template RunSummary simulate<float128>(BackendKind, const RunSetup<float128>&, const FrameSink<float128>&, const std::atomic<bool>*,
                                  const Progress&);
} // namespace shockchain
