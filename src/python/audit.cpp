/// \file
/// shockchain.audit(): the verdict of `shockchain audit` on an overlap/force history given as arrays.
/// The replay and the deviation rule are the library's audit_history() (src/shockchain/audit.hpp), the
/// command's; tests/python/test_against_command.py holds the two to the same verdict and numbers. The
/// printed resolution of a sample is half a unit in the last digit of its decimal text (for a Python
/// float, its shortest round-trip text), in SI units.
#include "binding.hpp"

#include "shockchain/audit.hpp"
#include "shockchain/history_csv.hpp"
#include "shockchain/scene_law.hpp"

namespace shockchain::python {

namespace {
template <class S>
py::dict audit_path(const Scene& sc, PairType type, const std::vector<Number>& hs, const std::vector<Number>& Fs,
                    const std::string& pair, const std::string& adhesion, double tolerance, double floor)
{
    const std::size_t n = hs.size();
    std::vector<S> h, F;
    std::vector<AuditResolution> res;
    h.reserve(n);
    F.reserve(n);
    res.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        h.push_back(hs[i].in<S>());
        F.push_back(Fs[i].in<S>());
        res.push_back({half_last_digit(hs[i].text), 1.0, half_last_digit(Fs[i].text), 1.0});
    }
    const auto sample = [](std::size_t i) { return "sample " + std::to_string(i + 1); };
    const AuditResult<S> r = audit_history<S>(sc, type, h, F, res, tolerance, floor, sample);
    const bool pass = r.pass();
    const auto ff = static_cast<std::size_t>(r.first_failure);
    py::dict regimes;
    for (const auto& [reg, st] : r.regimes) {
        py::dict d;
        d["samples"] = st.samples;
        d["max_abs_dev_N"] = st.max_abs_dev_N;
        d["max_rel_dev"] = st.max_rel_dev;
        d["failing"] = st.failing;
        regimes[py::str(std::string(regime_name(reg)))] = d;
    }
    py::dict out;
    out["input"] = "<arrays>";
    out["pair"] = pair;
    out["adhesion"] = adhesion;
    out["precision"] = std::string(precision_name<S>());
    out["tolerance"] = tolerance;
    out["floor"] = floor;
    out["samples"] = n;
    out["regimes"] = regimes;
    // The line the sample would have in a CSV with one header line (what the command reports).
    out["first_failure_line"] = pass ? py::object(py::none()) : py::object(py::int_(r.first_failure + 2));
    out["first_failure_regime"] =
        pass ? py::object(py::none()) : py::object(py::str(std::string(regime_name(r.regime[ff]))));
    out["verdict"] = pass ? "pass" : "fail";
    out["first_failure_sample"] = pass ? py::object(py::none()) : py::object(py::int_(r.first_failure));
    out["first_failure_F_ref_N"] = pass ? py::object(py::none()) : column(std::vector<S>{r.F_ref[ff]})[py::int_(0)];
    out["worst_ratio"] = r.worst_ratio;
    return out;
}

double real_arg(py::handle x, const char* name)
{
    if (py::isinstance<py::bool_>(x) || !(py::isinstance<py::float_>(x) || py::isinstance<py::int_>(x) ||
                                          py::isinstance(x, py::module_::import("numpy").attr("number"))))
        throw py::type_error(std::string(name) + ": expected a number");
    return py::float_(py::reinterpret_borrow<py::object>(x)).cast<double>();
}

py::dict audit(py::object h_m, py::object F_N, py::object pair, py::object adhesion, py::object tolerance,
               py::object floor, py::object precision, py::kwargs options)
{
    const double tol = real_arg(tolerance, "tolerance"), fl = real_arg(floor, "floor");
    check_audit_bounds(tol, fl);
    const std::string adh = adhesion_text(adhesion);
    const Scene sc = law_scene("", option_sets(options), adh);
    const std::string pair_s = pair_text(pair);
    const PairType type = parse_pair_type(pair_s);
    const std::vector<Number> hs = path_numbers(h_m, "h_m entry", false);
    const std::vector<Number> Fs = path_numbers(F_N, "F_N entry", false);
    if (hs.size() != Fs.size())
        throw InputError("h_m and F_N: " + std::to_string(hs.size()) + " and " + std::to_string(Fs.size()) +
                         " values; valid range: the same number of values");
    if (!py::isinstance<py::str>(precision)) throw py::type_error("precision: expected a str");
    return with_precision(precision.cast<std::string>(), [&](auto tag) {
        using S = typename decltype(tag)::type;
        return audit_path<S>(sc, type, hs, Fs, pair_s, adh, tol, fl);
    });
}
} // namespace

void bind_audit(py::module_& m)
{
    m.def("audit", &audit, py::arg("h_m"), py::arg("F_N"), py::arg("pair") = "particle-particle",
          py::arg("adhesion") = true, py::arg("tolerance") = 1e-6, py::arg("floor") = 1e-3,
          py::arg("precision") = "float128",
          R"doc(Replay an overlap/force history (h_m [m], F_N [N], compression positive) through the law and
return the verdict of `shockchain audit` as a dict: the fields of its --json report (pair, adhesion,
precision, tolerance, floor, samples, regimes, first_failure_line, first_failure_regime, verdict), plus
first_failure_sample (0-based), first_failure_F_ref_N (our force there) and worst_ratio (worst deviation
over allowed). Numbers are taken by their decimal text: a float by its shortest round-trip text, whose
last digit sets the input's resolution as it would in a CSV file. See docs/python.md.)doc");
}

} // namespace shockchain::python

