#pragma once
/// \file
/// The JSON files of a run, summary.json and manifest.json: written by `shockchain run`
/// (src/cli/run_cmd.cpp) and by the Python module's `run(out=...)` (src/python/), from one definition.

#include "shockchain/observers.hpp"
#include "shockchain/scene.hpp"

#include <string>
#include <vector>

namespace shockchain {

/// Shortest round-trip text of a double for JSON: null for NaN, 1e999 / -1e999 for the infinities.
std::string json_number(double x);

/// summary.json of a run in \p precision.
std::string summary_json(const RunSummary& r, const std::string& precision);

/// manifest.json: version, compiler, date, the scene file and its overrides, precision, backend and the
/// resolved scene.
std::string manifest_json(const Scene& sc, const std::string& scene_file, const std::string& precision,
                          const std::string& backend, const std::vector<std::string>& sets);

} // namespace shockchain
