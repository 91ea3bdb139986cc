/// \file
/// `shockchain audit`: replay another code's overlap/force history through our law (history carried,
/// extended precision by default) and report the deviations per regime, with a verdict. The replay and
/// the rule that judges each sample are the library's (src/shockchain/audit.hpp); this file reads the
/// CSV and writes the report and its --json form.
#include "cli/commands.hpp"

#include "shockchain/audit.hpp"
#include "shockchain/history_csv.hpp"
#include "shockchain/io.hpp"
#include "shockchain/scene_law.hpp"

#include <cstdio>
#include <iostream>

namespace shockchain::cli {

namespace {
template <class S>
int report(const AuditResult<S>& r, const std::vector<HistorySample>& samples, const AuditArgs& a)
{
    const bool pass = r.pass();
    const auto ff = static_cast<std::size_t>(r.first_failure);
    std::ostringstream o;
    o << "shockchain audit: " << a.input << " against the " << a.law.pair << " law, adhesion " << a.law.adhesion << ", "
      << precision_name<S>() << "\n";
    o << "tolerance " << a.tolerance << " relative to max(|F_ref|, " << a.floor << " * peak |F_ref| = "
      << a.floor * to_double(r.F_peak) << " N), plus the input's printed resolution\n";
    o << "regime       samples   max_abs_dev_N        max_rel_dev   failing\n";
    for (const auto& [reg, st] : r.regimes) {
        char line[160];
        std::snprintf(line, sizeof line, "%-12s %7ld   %-20.6e %-13.6e %ld\n", std::string(regime_name(reg)).c_str(),
                      st.samples, st.max_abs_dev_N, st.max_rel_dev, st.failing);
        o << line;
    }
    if (!pass) {
        const HistorySample& s = samples[ff];
        o << "first deviation beyond tolerance: line " << s.line << " (sample " << r.first_failure + 1 << ")"
          << (s.t_text.empty() ? "" : ", t = " + s.t_text + " (input units)") << ", h = " << s.h_text
          << " (x " << s.h_scale << " m), F = " << s.F_text << " (x " << s.F_scale << " N)"
          << ", ours F = " << fmt(r.F_ref[ff], 12) << " N, regime " << regime_name(r.regime[ff]) << "\n";
    }
    o << "verdict: " << (pass ? "PASS" : "FAIL") << " (worst deviation / allowed = " << r.worst_ratio << ")\n";
    std::cout << o.str();
    if (!a.json.empty()) {
        std::ostringstream j;
        j << "{\n  \"input\": \"" << a.input << "\",\n  \"pair\": \"" << a.law.pair << "\",\n  \"adhesion\": \""
          << a.law.adhesion << "\",\n  \"precision\": \"" << precision_name<S>() << "\",\n  \"tolerance\": " << a.tolerance
          << ",\n  \"floor\": " << a.floor << ",\n  \"samples\": " << samples.size() << ",\n  \"regimes\": {";
        bool first = true;
        for (const auto& [reg, st] : r.regimes) {
            j << (first ? "\n" : ",\n") << "    \"" << regime_name(reg) << "\": {\"samples\": " << st.samples
              << ", \"max_abs_dev_N\": " << st.max_abs_dev_N << ", \"max_rel_dev\": " << st.max_rel_dev
              << ", \"failing\": " << st.failing << "}";
            first = false;
        }
        j << "\n  },\n  \"first_failure_line\": ";
        if (pass) j << "null,\n  \"first_failure_regime\": null";
        else j << samples[ff].line << ",\n  \"first_failure_regime\": \"" << regime_name(r.regime[ff]) << '"';
        j << ",\n  \"verdict\": \"" << (pass ? "pass" : "fail") << "\"\n}\n";
        atomic_write(a.json, j.str());
    }
    return pass ? exit_ok : exit_audit_fail;
}
} // namespace

int audit_command(const AuditArgs& a)
{
    check_audit_bounds(a.tolerance, a.floor);
    const Scene sc = law_scene(a.law);
    const PairType type = parse_pair_type(a.law.pair);

    const std::vector<HistorySample> samples = read_history_csv(read_file(a.input), a.input);
    return with_precision(a.law.precision, [&](auto tag) {
        using S = typename decltype(tag)::type;
        return report(audit_history<S>(sc, type, samples, a.tolerance, a.floor), samples, a);
    });
}

} // namespace shockchain::cli
