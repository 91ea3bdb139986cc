/// \file
/// shockchain.contact(): the composed law along an overlap path, the columns of `shockchain contact`.
/// Each column is evaluated as src/cli/contact_cmd.cpp evaluates it, with the same library calls, so
/// that the two agree bit for bit (tests/python/test_against_command.py).
#include "binding.hpp"

#include "shockchain/scene_law.hpp"

namespace shockchain::python {

namespace {
template <class S> py::dict contact_path(const Scene& sc, PairType type, const std::vector<Number>& path)
{
    const ContactLaw<S> law = scene_law<S>(sc, type);
    const S chi_limit = chi_max(law);
    if (law.p.model == ContactModel::elastoplastic && law.p.adhesion && !(chi_limit < S(1)))
        throw InputError("parameters give chi = " + fmt(chi_limit, 6) +
                         " >= 1 (eq. (11)) at the yield overlap: the fully elastic unloading of eq. (15) does not "
                         "hold; valid range chi < 1");
    const std::size_t n = path.size();
    std::vector<S> h(n), F(n), a(n), h0(n), a0(n), k(n), e(n), work(n), chi(n);
    py::list regime;
    ContactHistory<S> hist;
    for (std::size_t i = 0; i < n; ++i) {
        h[i] = path[i].in<S>();
        F[i] = update(law, hist, h[i]);
        a[i] = contact_radius(law, hist, h[i]);
        k[i] = stiffness(law, hist, h[i]);
        const ContactEnergy<S> en = energy(law, hist, h[i]);
        e[i] = en.recoverable();
        work[i] = en.work_rep + en.work_adh;
        chi[i] = hist.yielded ? unloading::chi(law.p.w, law.p.E_star, law.p.p0, hist.a0) : S(0);  // eq. (11)
        h0[i] = hist.h0;
        a0[i] = hist.a0;
        regime.append(py::str(std::string(regime_name(hist.regime))));
        if (!is_finite(F[i]) || !is_finite(k[i]))
            throw NumericalError("contact law gave a non-finite value at h = " + path[i].text + " m (regime " +
                                 std::string(regime_name(hist.regime)) + ")");
    }
    py::dict out;
    out["h_m"] = column(h);
    out["F_N"] = column(F);
    out["a_m"] = column(a);
    out["regime"] = py::module_::import("numpy").attr("array")(regime, py::arg("dtype") = "U9");
    out["h0_m"] = column(h0);
    out["a0_m"] = column(a0);
    out["stiffness_N_per_m"] = column(k);
    out["energy_J"] = column(e);
    out["work_J"] = column(work);
    out["chi"] = column(chi);
    return out;
}

py::dict contact(py::object h_m, py::object pair, py::object adhesion, py::object precision, py::kwargs options)
{
    const std::vector<std::string> sets = option_sets(options);
    const Scene sc = law_scene(sets, adhesion_text(adhesion));
    const PairType type = parse_pair(pair_text(pair));
    const std::vector<Number> path = path_numbers(h_m);
    if (!py::isinstance<py::str>(precision)) throw py::type_error("precision: expected a str");
    return with_precision(precision.cast<std::string>(), [&](auto tag) {
        using S = typename decltype(tag)::type;
        return contact_path<S>(sc, type, path);
    });
}
} // namespace

void bind_contact(py::module_& m)
{
    m.def("contact", &contact, py::arg("h_m"), py::arg("pair") = "particle-particle", py::arg("adhesion") = true,
          py::arg("precision") = "double",
          R"doc(Evaluate the contact law along a path of overlaps h_m [m], the history carried from one to the next.

Returns a dict of numpy arrays with the columns of `shockchain contact`: h_m, F_N, a_m, regime, h0_m,
a0_m, stiffness_N_per_m, energy_J, work_J, chi. precision: "double" (float64), "long-double"
(numpy.longdouble), "float128" or "mp50" (object arrays of exact mpmath.mpf; mpmath.mp.prec is raised to
113 or 168 bits if lower). options: scene keys, full (**{"contact.c2": 1.43}) or by their last part
(c2=1.43, yield_rule="net_force", adhesion_radius="plastic"). Bad input raises ValueError with the
command's message. See docs/python.md.)doc");
}

} // namespace shockchain::python
