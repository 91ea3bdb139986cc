/// \file
/// shockchain.run(): integrate a scene in memory. A thin wrapper over the driver of
/// src/shockchain/simulate.hpp (make_setup(), simulate()), with the frames the command writes to
/// series.csv, particles.csv and contacts.csv (src/cli/run_cmd.cpp) kept as numpy structured arrays
/// that share the memory of the rows (no copy), and the fields of summary.json as a dict; files only
/// when asked (out=, written by run_files.cpp). Everything
/// that knows the driver is in this file, so that it can be re-pointed when the driver changes.
#include "run_result.hpp"

#include "shockchain/run_output.hpp"
#include "shockchain/simulate.hpp"
#include "shockchain/version.hpp"

#include <pybind11/stl.h>

#include <cstdint>
#include <unistd.h>

namespace shockchain::python {

namespace {

/// The numpy dtype of a row type, field by field (name, format, offset), with the row's size.
py::object dtype(const std::vector<std::tuple<const char*, const char*, std::size_t>>& fields, std::size_t itemsize)
{
    py::list names, formats, offsets;
    for (const auto& [n, f, o] : fields) names.append(n), formats.append(f), offsets.append(o);
    py::dict d;
    d["names"] = names;
    d["formats"] = formats;
    d["offsets"] = offsets;
    d["itemsize"] = itemsize;
    return py::module_::import("numpy").attr("dtype")(d);
}

#define SC_FIELD(T, name, fmt) std::tuple<const char*, const char*, std::size_t>{#name, fmt, offsetof(T, name)}

py::object series_dtype()
{
    using T = SeriesRow;
    return dtype({SC_FIELD(T, time_s, "<f8"), SC_FIELD(T, hammer_displacement_m, "<f8"),
                  SC_FIELD(T, hammer_velocity_m_per_s, "<f8"), SC_FIELD(T, hammer_ke_J, "<f8"),
                  SC_FIELD(T, particles_ke_J, "<f8"), SC_FIELD(T, hydraulic_work_J, "<f8"),
                  SC_FIELD(T, elastic_energy_J, "<f8"), SC_FIELD(T, plastic_dissipation_J, "<f8"),
                  SC_FIELD(T, adhesion_work_J, "<f8"), SC_FIELD(T, energy_residual_J, "<f8"),
                  SC_FIELD(T, front_particle, "<i8"), SC_FIELD(T, stability_margin_min, "<f8")},
                 sizeof(T));
}
py::object particle_dtype()
{
    using T = ParticleRow;
    return dtype({SC_FIELD(T, time_s, "<f8"), SC_FIELD(T, particle, "<i8"), SC_FIELD(T, displacement_m, "<f8"),
                  SC_FIELD(T, velocity_m_per_s, "<f8"), SC_FIELD(T, net_force_N, "<f8")},
                 sizeof(T));
}
py::object contact_dtype()
{
    using T = ContactRow;
    return dtype({SC_FIELD(T, time_s, "<f8"), SC_FIELD(T, contact, "<i8"), SC_FIELD(T, overlap_m, "<f8"),
                  SC_FIELD(T, force_N, "<f8"), SC_FIELD(T, contact_radius_m, "<f8"), SC_FIELD(T, regime, "<U9")},
                 sizeof(T));
}
#undef SC_FIELD

/// A view of \p rows as a structured array; \p owner (the RunResult) keeps the memory alive.
template <class Row> py::array view(std::vector<Row>& rows, const py::object& dt, py::handle owner)
{
    return py::array(py::dtype::from_args(dt), {static_cast<py::ssize_t>(rows.size())},
                     {static_cast<py::ssize_t>(sizeof(Row))}, rows.data(), owner);
}

/// summary.json as a dict: the file's text (run_output.hpp, the same as the command's) read by json.loads.
py::dict summary_dict(const RunSummary& r, const std::string& precision)
{
    return py::module_::import("json").attr("loads")(summary_json(r, precision));
}

/// The frames are kept in memory (the command streams them to files): refuse up front a run whose
/// frames would not fit in this machine's memory, and a step count beyond 64-bit integers.
template <class S> void check_frames_fit(const RunSetup<S>& setup, const Scene& sc, bool want_p, bool want_c)
{
    const std::string keys = "time.end_s = " + sc.text("time.end_s") + ", output.interval_s = " + sc.text("output.interval_s");
    if (setup.steps < 1)
        throw InputError("scene key 'time.end_s' = " + sc.text("time.end_s") + ": the number of time steps of " +
                         fmt(setup.model.dt, 6) + " s is beyond 64-bit integers; valid range: end time / dt < 2^63");
    const auto n = static_cast<double>(setup.model.n);
    const double frames = static_cast<double>(setup.steps / setup.out_every) + 2;
    const double bytes = frames * (sizeof(SeriesRow) + (want_p ? n * sizeof(ParticleRow) : 0.0) +
                                   (want_c ? (n + 1) * sizeof(ContactRow) : 0.0));
    const double memory = static_cast<double>(sysconf(_SC_PHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGESIZE));
    if (bytes > memory) {
        const std::string msg = "the run's frames would take " + fmt(bytes / 1e9, 3) + " GB, more than this machine's " +
                                fmt(memory / 1e9, 3) + " GB of memory (" + keys +
                                "): raise output.interval_s, lower time.end_s or set output.particles = false and "
                                "output.contacts = false";
        PyErr_SetString(PyExc_MemoryError, msg.c_str());
        throw py::error_already_set();
    }
}

template <class S> void run_into(const Scene& sc, RunResult& res, const std::string& precision)
{
    const RunSetup<S> setup = make_setup<S>(sc);
    const bool want_p = sc.boolean("output.particles"), want_c = sc.boolean("output.contacts");
    check_frames_fit(setup, sc, want_p, want_c);
    const double dt = to_double(setup.model.dt);
    const FrameSink<S> sink = [&](const ChainModel<S>& md, const ChainState<S>& st, const Ledger<S>& L, int front,
                                  double margin) {
        const double t = dt * static_cast<double>(st.step);
        res.series.push_back({t, to_double(st.uH), to_double(st.vH), to_double(L.ke_hammer), to_double(L.ke_particles),
                              to_double(L.hydraulic_work), to_double(L.elastic), to_double(L.dissipation),
                              to_double(L.adhesion_work), to_double(L.residual), static_cast<std::int64_t>(front + 1),
                              margin});
        if (want_p)
            for (int i = 0; i < md.n; ++i) {
                const auto k = static_cast<std::size_t>(i);
                res.particles.push_back({t, static_cast<std::int64_t>(i + 1), to_double(st.u[k]), to_double(st.v[k]),
                                         to_double(st.F[k])});
            }
        if (want_c)
            for (int j = 0; j <= md.n; ++j) {
                if (!contact_active(md, j)) continue;
                const auto k = static_cast<std::size_t>(j);
                const S h = overlap(md, st, j);
                ContactRow row{t, static_cast<std::int64_t>(j), to_double(h), to_double(st.f[k]),
                               to_double(contact_radius(law_of(md, j), st.hist[k], h)), {}};
                const std::string_view name = regime_name(st.hist[k].regime);
                for (std::size_t c = 0; c < name.size() && c < 9; ++c) row.regime[c] = static_cast<char32_t>(name[c]);
                res.contacts.push_back(row);
            }
    };
    // Ctrl-C: the driver polls this flag; the Python signal handler runs in the progress callback.
    std::atomic<bool> interrupted{false};
    const Progress progress = [&](double) {
        if (PyErr_CheckSignals() != 0) interrupted.store(true);
    };
    RunSummary sum;
    try {
        sum = simulate(BackendKind::reference, setup, sink, &interrupted, progress);
    } catch (const IoError&) {
        if (interrupted.load()) throw py::error_already_set();  // the KeyboardInterrupt PyErr_CheckSignals() set
        throw;
    }
    res.summary = summary_dict(sum, precision);
    res.sum = sum;
    res.want_particles = want_p;
    res.want_contacts = want_c;
}

/// The scene argument of run(): a TOML file (str or os.PathLike) or a dict, nested ({"chain": {"count": 10}})
/// or with dotted keys ({"chain.count": 10}); each dict entry is applied as `--set KEY=VALUE`.
void dict_sets(const py::dict& d, const std::string& prefix, std::vector<std::string>& sets)
{
    for (const auto& [k, v] : d) {
        if (!py::isinstance<py::str>(k)) throw py::type_error("scene dict: keys must be str");
        const std::string key = prefix + k.cast<std::string>();
        if (py::isinstance<py::dict>(v)) {
            dict_sets(py::reinterpret_borrow<py::dict>(v), key + ".", sets);
            continue;
        }
        find_key(key);  // the scene layer's error for an unknown key
        sets.push_back(key + "=" + value_text(v, key));
    }
}

RunResult run(py::object scene, py::object set, py::object precision, py::object out, py::object force)
{
    Scene sc;
    std::vector<std::string> applied;  // every --set-like assignment, for manifest.json
    std::string scene_file;
    if (py::isinstance<py::dict>(scene)) {
        std::vector<std::string> sets;
        dict_sets(py::reinterpret_borrow<py::dict>(scene), "", sets);
        for (const auto& s : sets) sc.set(s), applied.push_back(s);
    } else if (py::isinstance<py::str>(scene) || py::hasattr(scene, "__fspath__")) {
        scene_file = py::str(py::module_::import("os").attr("fspath")(scene));
        sc = Scene::from_file(scene_file);
    } else {
        throw py::type_error("scene: expected a TOML file path or a dict of scene keys");
    }
    if (!set.is_none()) {
        if (py::isinstance<py::dict>(set)) {
            std::vector<std::string> sets;
            dict_sets(py::reinterpret_borrow<py::dict>(set), "", sets);
            for (const auto& s : sets) sc.set(s), applied.push_back(s);
        } else if (py::isinstance<py::str>(set)) {
            sc.set(set.cast<std::string>());
            applied.push_back(set.cast<std::string>());
        } else if (py::isinstance<py::iterable>(set)) {
            for (py::handle s : set) {
                if (!py::isinstance<py::str>(s)) throw py::type_error("set: expected \"KEY=VALUE\" strings");
                sc.set(s.cast<std::string>());
                applied.push_back(s.cast<std::string>());
            }
        } else {
            throw py::type_error("set: expected a \"KEY=VALUE\" string, a list of them or a dict");
        }
    }
    if (!py::isinstance<py::str>(precision)) throw py::type_error("precision: expected a str");
    const std::string p = precision.cast<std::string>();
    if (!out.is_none() && !py::isinstance<py::str>(out) && !py::hasattr(out, "__fspath__"))
        throw py::type_error("out: expected a folder path (str or os.PathLike) or None");
    if (!py::isinstance<py::bool_>(force)) throw py::type_error("force: expected True or False");
    const std::string out_dir = out.is_none() ? "" : std::string(py::str(py::module_::import("os").attr("fspath")(out)));
    std::error_code ec;
    if (!out_dir.empty() && std::filesystem::exists(out_dir, ec) && !force.cast<bool>())  // before the run, as the command
        throw IoError("output directory '" + out_dir + "' exists; pass --force to replace it");
    RunResult res;
    res.precision = p;
    res.scene_file = scene_file;
    res.sets = applied;
    res.scene = sc;
    with_precision(p, [&](auto tag) {
        using S = typename decltype(tag)::type;
        run_into<S>(sc, res, p);
        return 0;
    });
    if (!out_dir.empty()) write_run(res, out_dir, force.cast<bool>());
    return res;
}
} // namespace

void bind_run(py::module_& m)
{
    py::class_<RunResult>(m, "Run", "Result of shockchain.run(): summary (dict) and the frames as structured arrays")
        .def_property_readonly("summary", [](const RunResult& r) { return r.summary; },
                               "the fields of summary.json (NaN as None, as json.load gives null)")
        .def_property_readonly(
            "series", [](py::object self) { return view(self.cast<RunResult&>().series, series_dtype(), self); },
            "the rows of series.csv (a view of the run's memory)")
        .def_property_readonly(
            "particles", [](py::object self) { return view(self.cast<RunResult&>().particles, particle_dtype(), self); },
            "the rows of particles.csv (empty when output.particles = false)")
        .def_property_readonly(
            "contacts", [](py::object self) { return view(self.cast<RunResult&>().contacts, contact_dtype(), self); },
            "the rows of contacts.csv (empty when output.contacts = false)");
    m.def("run", &run, py::arg("scene"), py::arg("set") = py::none(), py::arg("precision") = "double",
          py::kw_only(), py::arg("out") = py::none(), py::arg("force") = false,
          R"doc(Integrate a scene: a TOML file path or a dict of scene keys (nested or dotted). set: "KEY=VALUE"
overrides (a str, a list of them, or a dict) applied after the scene, as `shockchain run --set`. Writes no
files. Returns a Run with .summary (the dict of summary.json) and .series, .particles, .contacts as numpy
structured arrays with the columns of the command's CSV files. out="folder" (keyword) also writes the
command's output folder (series.csv, particles.csv, contacts.csv, summary.json, manifest.json); force=True
replaces an existing one. The frames are float64 in every precision,
as in the command's files; precision sets the arithmetic of the integration. See docs/python.md.)doc");
}

} // namespace shockchain::python
