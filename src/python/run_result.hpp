#pragma once
/// \file
/// The frames and summary of shockchain.run() (run.cpp), and the writer of its optional output folder
/// (run_files.cpp).

#include "binding.hpp"

#include "shockchain/simulate.hpp"

#include <cstdint>
#include <filesystem>

namespace shockchain::python {

/// One row of series.csv.
struct SeriesRow {
    double time_s, hammer_displacement_m, hammer_velocity_m_per_s, hammer_ke_J, particles_ke_J, hydraulic_work_J,
        elastic_energy_J, plastic_dissipation_J, adhesion_work_J, energy_residual_J;
    std::int64_t front_particle;
    double stability_margin_min;
};
/// One row of particles.csv.
struct ParticleRow {
    double time_s;
    std::int64_t particle;
    double displacement_m, velocity_m_per_s, net_force_N;
};
/// One row of contacts.csv.
struct ContactRow {
    double time_s;
    std::int64_t contact;
    double overlap_m, force_N, contact_radius_m;
    char32_t regime[9];  ///< numpy 'U9': UCS-4, NUL-padded
};

/// Result of run(): the frames and the summary.
struct RunResult {
    std::vector<SeriesRow> series;
    std::vector<ParticleRow> particles;
    std::vector<ContactRow> contacts;
    py::dict summary;
    RunSummary sum;                    ///< the numbers of summary.json
    std::string precision;
    std::string scene_file;            ///< the scene file, empty for a dict scene
    std::vector<std::string> sets;     ///< the overrides, as `--set` assignments (a dict scene's entries first)
    Scene scene;                       ///< the resolved scene
    bool want_particles = true, want_contacts = true;
};

/// Write \p r into the folder \p out as `shockchain run --out` does: series.csv, particles.csv,
/// contacts.csv (when the scene asks for them), summary.json, manifest.json, through a temporary folder
/// renamed at the end. IoError, with the command's message, when \p out exists and \p force is false.
void write_run(const RunResult& r, const std::filesystem::path& out, bool force);


} // namespace shockchain::python
