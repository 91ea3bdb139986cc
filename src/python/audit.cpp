/// \file
/// shockchain.audit(): the verdict of `shockchain audit` on an overlap/force history given as arrays.
///
/// The replay and the deviation rule are those of src/cli/audit_cmd.cpp (restated here, where the
/// command keeps them in its own file; tests/python/test_against_command.py holds the two to the same
/// verdict and numbers). A sample fails when
/// \f[ |F_i - F^{ref}_i| > \mathrm{tol}\cdot\max(|F^{ref}_i|,\ \mathrm{floor}\cdot\max_j|F^{ref}_j|)
///     + |k_i|\,\delta h_i + \delta F_i \f]
/// with \f$k_i\f$ our repulsive tangent stiffness and \f$\delta h_i\f$, \f$\delta F_i\f$ half a unit in the
/// last digit of the input's decimal text (for a Python float, its shortest round-trip text).
#include "binding.hpp"

#include "shockchain/history_csv.hpp"
#include "shockchain/scene_law.hpp"

#include <cmath>
#include <map>

namespace shockchain::python {

namespace {
struct RegimeStats {
    long count = 0;
    double max_abs = 0, max_rel = 0;
    long fails = 0;
};

template <class S>
py::dict audit_path(const ContactLaw<S>& law, const std::vector<Number>& hs, const std::vector<Number>& Fs,
                    const std::string& pair, const std::string& adhesion, double tolerance, double floor)
{
    using std::abs;
    const std::size_t n = hs.size();
    ContactHistory<S> hist;
    std::vector<S> Fref(n), kref(n);
    std::vector<Regime> reg(n);
    S Fpeak = S(0);
    for (std::size_t i = 0; i < n; ++i) {
        const S h = hs[i].in<S>();
        Fref[i] = update(law, hist, h);
        kref[i] = stiffness(law, hist, h, true);
        reg[i] = hist.regime;
        if (!is_finite(Fref[i]))
            throw NumericalError("law gave a non-finite force at sample " + std::to_string(i + 1));
        Fpeak = std::max(Fpeak, S(abs(Fref[i])));
    }
    std::map<Regime, RegimeStats> stats;
    long first_fail = -1;
    double worst_ratio = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const S Fin = Fs[i].in<S>();
        const double dev = to_double(abs(Fin - Fref[i]));
        const double scale = std::max(to_double(abs(Fref[i])), floor * to_double(Fpeak));
        const double resolution = to_double(abs(kref[i])) * half_last_digit(hs[i].text) + half_last_digit(Fs[i].text);
        const double allowed = tolerance * scale + resolution;
        auto& st = stats[reg[i]];
        ++st.count;
        st.max_abs = std::max(st.max_abs, dev);
        st.max_rel = std::max(st.max_rel, scale > 0 ? dev / scale : 0.0);
        if (dev > allowed) {
            ++st.fails;
            if (first_fail < 0) first_fail = static_cast<long>(i);
        }
        if (allowed > 0) worst_ratio = std::max(worst_ratio, dev / allowed);
    }
    const bool pass = first_fail < 0;
    py::dict regimes;
    for (const auto& [r, st] : stats) {
        py::dict d;
        d["samples"] = st.count;
        d["max_abs_dev_N"] = st.max_abs;
        d["max_rel_dev"] = st.max_rel;
        d["failing"] = st.fails;
        regimes[py::str(std::string(regime_name(r)))] = d;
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
    out["first_failure_line"] = pass ? py::object(py::none()) : py::object(py::int_(first_fail + 2));
    out["first_failure_regime"] =
        pass ? py::object(py::none()) : py::object(py::str(std::string(regime_name(reg[static_cast<std::size_t>(first_fail)]))));
    out["verdict"] = pass ? "pass" : "fail";
    out["first_failure_sample"] = pass ? py::object(py::none()) : py::object(py::int_(first_fail));
    out["first_failure_F_ref_N"] = pass ? py::object(py::none()) : column(std::vector<S>{Fref[static_cast<std::size_t>(first_fail)]})[py::int_(0)];
    out["worst_ratio"] = worst_ratio;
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
    if (!(tol > 0) || !std::isfinite(tol)) throw UsageError("--tolerance " + std::to_string(tol) + ": valid range (0, inf)");
    if (!(fl >= 0) || !(fl < 1)) throw UsageError("--floor " + std::to_string(fl) + ": valid range [0, 1)");
    const std::string adh = adhesion_text(adhesion);
    const Scene sc = law_scene(option_sets(options), adh);
    const std::string pair_s = pair_text(pair);
    const PairType type = parse_pair(pair_s);
    const std::vector<Number> hs = path_numbers(h_m, "h_m entry", false);
    const std::vector<Number> Fs = path_numbers(F_N, "F_N entry", false);
    if (hs.size() != Fs.size())
        throw InputError("h_m and F_N: " + std::to_string(hs.size()) + " and " + std::to_string(Fs.size()) +
                         " values; valid range: the same number of values");
    if (!py::isinstance<py::str>(precision)) throw py::type_error("precision: expected a str");
    return with_precision(precision.cast<std::string>(), [&](auto tag) {
        using S = typename decltype(tag)::type;
        return audit_path<S>(scene_law<S>(sc, type), hs, Fs, pair_s, adh, tol, fl);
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
