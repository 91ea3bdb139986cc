/// \file
/// `shockchain run SCENE`: integrate a scene and write summary.json, manifest.json and the CSV time
/// series into an output directory, atomically (a temporary directory renamed on success).
#include "cli/commands.hpp"

#include "shockchain/run_output.hpp"
#include "shockchain/simulate.hpp"
#include "shockchain/version.hpp"

#include <charconv>
#include <csignal>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <unistd.h>

namespace shockchain::cli {

namespace fs = std::filesystem;

namespace {
std::atomic<bool> g_interrupted{false};
extern "C" void on_signal(int) { g_interrupted.store(true); }

/// Buffered CSV file in the temporary output directory.
class Csv {
public:
    Csv(const fs::path& p, const std::string& header) : path_(p), f_(std::fopen(p.c_str(), "wb"))
    {
        if (!f_) throw IoError("cannot write '" + p.string() + "'");
        std::setvbuf(f_, nullptr, _IOFBF, 1 << 20);
        std::fputs(header.c_str(), f_);
        std::fputc('\n', f_);
    }
    ~Csv()
    {
        if (f_) std::fclose(f_);
    }
    Csv(const Csv&) = delete;
    Csv& operator=(const Csv&) = delete;
    void field(double x)
    {
        char buf[32];
        const auto r = std::to_chars(buf, buf + sizeof buf, x);
        std::fwrite(buf, 1, static_cast<std::size_t>(r.ptr - buf), f_);
    }
    void field(long long x) { std::fprintf(f_, "%lld", x); }
    void field(std::string_view s) { std::fwrite(s.data(), 1, s.size(), f_); }
    void sep() { std::fputc(',', f_); }
    void end() { std::fputc('\n', f_); }
    void close()
    {
        if (f_ && (std::fflush(f_) != 0 || std::ferror(f_))) throw IoError("cannot write '" + path_.string() + "'");
        if (f_) std::fclose(f_);
        f_ = nullptr;
    }

private:
    fs::path path_;
    std::FILE* f_;
};

template <class... T> void row(Csv& c, const T&... xs)
{
    bool first = true;
    ((first ? void(first = false) : c.sep(), c.field(xs)), ...);
    c.end();
}

/// Write the CSV series of one run into \p dir; returns the summary.
template <class S> RunSummary run_into(const Scene& sc, const fs::path& dir, bool quiet, BackendKind backend)
{
    const RunSetup<S> setup = make_setup<S>(sc);
    const bool want_p = sc.boolean("output.particles"), want_c = sc.boolean("output.contacts");
    Csv series(dir / "series.csv",
               "time_s,hammer_displacement_m,hammer_velocity_m_per_s,hammer_ke_J,particles_ke_J,hydraulic_work_J,"
               "elastic_energy_J,plastic_dissipation_J,adhesion_work_J,energy_residual_J,front_particle,"
               "stability_margin_min");
    std::optional<Csv> parts, conts;
    if (want_p) parts.emplace(dir / "particles.csv", "time_s,particle,displacement_m,velocity_m_per_s,net_force_N");
    if (want_c) conts.emplace(dir / "contacts.csv", "time_s,contact,overlap_m,force_N,contact_radius_m,regime");
    const double dt = to_double(setup.model.dt);
    const FrameSink<S> sink = [&](const ChainModel<S>& md, const ChainState<S>& st, const Ledger<S>& L, int front,
                                  double margin) {
        const double t = dt * static_cast<double>(st.step);
        row(series, t, to_double(st.uH), to_double(st.vH), to_double(L.ke_hammer), to_double(L.ke_particles),
            to_double(L.hydraulic_work), to_double(L.elastic), to_double(L.dissipation), to_double(L.adhesion_work),
            to_double(L.residual), static_cast<long long>(front + 1), margin);
        if (parts)
            for (int i = 0; i < md.n; ++i) {
                const auto k = static_cast<std::size_t>(i);
                row(*parts, t, static_cast<long long>(i + 1), to_double(st.u[k]), to_double(st.v[k]), to_double(st.F[k]));
            }
        if (conts)
            for (int j = 0; j <= md.n; ++j) {
                if (!contact_active(md, j)) continue;
                const auto k = static_cast<std::size_t>(j);
                const S h = overlap(md, st, j);
                row(*conts, t, static_cast<long long>(j), to_double(h), to_double(st.f[k]),
                    to_double(contact_radius(law_of(md, j), st.hist[k], h)), regime_name(st.hist[k].regime));
            }
    };
    const bool tty = !quiet && ::isatty(STDERR_FILENO);
    const Progress progress = [&](double frac) {
        if (!tty) return;
        const int w = 40, done = static_cast<int>(frac * w);
        std::fprintf(stderr, "\r[%.*s%*s] %3d%%", done, "########################################", w - done, "",
                     static_cast<int>(frac * 100));
        std::fflush(stderr);
    };
    RunSummary sum = simulate(backend, setup, sink, &g_interrupted, progress);
    if (tty) std::fprintf(stderr, "\r%*s\r", 50, "");
    series.close();
    if (parts) parts->close();
    if (conts) conts->close();
    return sum;
}
/// ".NAME.WHAT.PID": a hidden sibling of the output directory \p out for this process.
std::string hidden_name(const fs::path& out, const char* what)
{
    std::string s(".");
    s.append(out.filename().string()).append(".").append(what).append(".").append(std::to_string(::getpid()));
    return s;
}
} // namespace

int run_command(const RunArgs& a)
{
    Scene sc = Scene::from_file(a.scene);
    for (const auto& s : a.sets) sc.set(s);
    const fs::path out = a.out.empty() ? fs::path("out") / fs::path(a.scene).stem() : fs::path(a.out);
    std::error_code ec;
    if (fs::exists(out, ec) && !a.force)
        throw IoError("output directory '" + out.string() + "' exists; pass --force to replace it");
    with_precision(a.precision, [](auto) { return 0; });  // validate --precision and --backend before any work
    const BackendKind backend = parse_backend(a.backend);

    const fs::path parent = out.has_parent_path() ? out.parent_path() : fs::path(".");
    fs::create_directories(parent, ec);
    const fs::path tmp = parent / hidden_name(out, "tmp");
    // The handlers go in before the temporary directory exists, so no signal can leave it behind.
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    fs::remove_all(tmp, ec);
    if (!fs::create_directory(tmp, ec)) throw IoError("cannot create '" + tmp.string() + "': " + ec.message());
    try {
        const RunSummary sum = with_precision(a.precision, [&](auto tag) {
            using S = typename decltype(tag)::type;
            return run_into<S>(sc, tmp, a.quiet, backend);
        });
        atomic_write(tmp / "manifest.json", manifest_json(sc, a.scene, a.precision, a.backend, a.sets));
        atomic_write(tmp / "summary.json", summary_json(sum, a.precision));
        if (fs::exists(out, ec)) {
            const fs::path old = parent / hidden_name(out, "old");
            fs::rename(out, old);
            fs::rename(tmp, out);
            fs::remove_all(old, ec);
        } else {
            fs::rename(tmp, out);
        }
        if (sum.radius_warning)
            std::fprintf(stderr, "shockchain run: warning: largest contact radius is %.3g R, beyond "
                                 "limits.warn_radius_ratio = %s (small-strain contact theory, docs/ambiguities.md A7)\n",
                         sum.max_radius_ratio, sc.text("limits.warn_radius_ratio").c_str());
        if (!a.quiet) {
            std::fprintf(stderr, "shockchain run: %s -> %s (%lld steps, dt = %.4g s, %.3g s wall, %.3g contact-steps/s)\n",
                         a.scene.c_str(), out.c_str(), sum.steps, sum.time_step_s, sum.wall_time_s,
                         sum.contact_steps_per_s);
        }
    } catch (...) {
        fs::remove_all(tmp, ec);
        throw;
    }
    return exit_ok;
}

} // namespace shockchain::cli
