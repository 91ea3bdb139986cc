/// \file
/// The output folder of shockchain.run(out=...): the files of `shockchain run --out`, in the command's
/// formats (src/cli/run_cmd.cpp: shortest round-trip numbers, the same headers, summary.json fields and
/// manifest.json layout), so that one folder reads as the other; tests/python/test_against_command.py
/// compares them file by file.
#include "run_result.hpp"

#include "shockchain/run_output.hpp"

#include <charconv>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace shockchain::python {

namespace fs = std::filesystem;

namespace {
std::string field(double x)
{
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, x);
    return std::string(buf, r.ptr);
}
std::string field(std::int64_t x) { return std::to_string(x); }

std::string regime_text(const char32_t (&r)[9])
{
    std::string s;
    for (char32_t c : r) {
        if (c == 0) break;
        s += static_cast<char>(c);
    }
    return s;
}

std::string series_csv(const std::vector<SeriesRow>& rows)
{
    std::string o = "time_s,hammer_displacement_m,hammer_velocity_m_per_s,hammer_ke_J,particles_ke_J,hydraulic_work_J,"
                    "elastic_energy_J,plastic_dissipation_J,adhesion_work_J,energy_residual_J,front_particle,"
                    "stability_margin_min\n";
    for (const auto& r : rows)
        o += field(r.time_s) + ',' + field(r.hammer_displacement_m) + ',' + field(r.hammer_velocity_m_per_s) + ',' +
             field(r.hammer_ke_J) + ',' + field(r.particles_ke_J) + ',' + field(r.hydraulic_work_J) + ',' +
             field(r.elastic_energy_J) + ',' + field(r.plastic_dissipation_J) + ',' + field(r.adhesion_work_J) + ',' +
             field(r.energy_residual_J) + ',' + field(r.front_particle) + ',' + field(r.stability_margin_min) + '\n';
    return o;
}

std::string particles_csv(const std::vector<ParticleRow>& rows)
{
    std::string o = "time_s,particle,displacement_m,velocity_m_per_s,net_force_N\n";
    for (const auto& r : rows)
        o += field(r.time_s) + ',' + field(r.particle) + ',' + field(r.displacement_m) + ',' + field(r.velocity_m_per_s) +
             ',' + field(r.net_force_N) + '\n';
    return o;
}

std::string contacts_csv(const std::vector<ContactRow>& rows)
{
    std::string o = "time_s,contact,overlap_m,force_N,contact_radius_m,regime\n";
    for (const auto& r : rows)
        o += field(r.time_s) + ',' + field(r.contact) + ',' + field(r.overlap_m) + ',' + field(r.force_N) + ',' +
             field(r.contact_radius_m) + ',' + regime_text(r.regime) + '\n';
    return o;
}

} // namespace

void write_run(const RunResult& r, const fs::path& out, bool force)
{
    std::error_code ec;
    if (fs::exists(out, ec) && !force)
        throw IoError("output directory '" + out.string() + "' exists; pass --force to replace it");
    const fs::path parent = out.has_parent_path() ? out.parent_path() : fs::path(".");
    fs::create_directories(parent, ec);
    const fs::path tmp = parent / ("." + out.filename().string() + ".tmp." + std::to_string(::getpid()));
    fs::remove_all(tmp, ec);
    if (!fs::create_directory(tmp, ec)) throw IoError("cannot create '" + tmp.string() + "': " + ec.message());
    try {
        atomic_write(tmp / "series.csv", series_csv(r.series));
        if (r.want_particles) atomic_write(tmp / "particles.csv", particles_csv(r.particles));
        if (r.want_contacts) atomic_write(tmp / "contacts.csv", contacts_csv(r.contacts));
        atomic_write(tmp / "manifest.json", manifest_json(r.scene, r.scene_file, r.precision, r.sum.backend, r.sets));
        atomic_write(tmp / "summary.json", summary_json(r.sum, r.precision));
        if (fs::exists(out, ec)) {
            const fs::path old = parent / ("." + out.filename().string() + ".old." + std::to_string(::getpid()));
            fs::rename(out, old);
            fs::rename(tmp, out);
            fs::remove_all(old, ec);
        } else {
            fs::rename(tmp, out);
        }
    } catch (...) {
        fs::remove_all(tmp, ec);
        throw;
    }
}

} // namespace shockchain::python
