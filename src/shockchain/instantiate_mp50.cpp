/// \file
/// The run driver, the events integrator and the scene layer compiled for mp50 (declared `extern template`
/// in simulate.hpp and events/events_api.hpp, so that each scalar type is compiled once, in its own
/// translation unit).
#include "shockchain/events/simulate_events.hpp"
#include "shockchain/simulate.hpp"

namespace shockchain {
template RunSetup<mp50> make_setup<mp50>(const Scene&);
template RunSummary simulate<mp50>(BackendKind, const RunSetup<mp50>&, const FrameSink<mp50>&, const std::atomic<bool>*,
                                  const Progress&);
template events::EventsStats<mp50> events::integrate_events<mp50>(const ChainModel<mp50>&, events::EventsState<mp50>&, mp50, mp50,
                                                                  mp50, const std::type_identity_t<events::EventsObserver<mp50>>&,
                                                                  const events::EventsOptions<mp50>&);
} // namespace shockchain
