#pragma once
/// \file
/// The subcommands of `shockchain` and their arguments.

#include "shockchain/pairs.hpp"
#include "shockchain/scene.hpp"

#include <string>
#include <vector>

namespace shockchain::cli {

/// The options that pick one contact law: shared by `contact` and `audit`.
struct LawArgs {
    std::string pair = "particle-particle";
    std::string adhesion = "on";
    std::string precision;
    std::string scene;
    std::vector<std::string> sets;
};
/// The scene of a LawArgs: the scene file (or the defaults), the --set overrides, then --adhesion
/// (shockchain::law_scene()).
Scene law_scene(const LawArgs& a);

struct ContactArgs {
    LawArgs law{"particle-particle", "on", "double", "", {}};
    std::string path;
    int digits = 0;
    std::string out;
};
int contact_command(const ContactArgs& a);

struct RunArgs {
    std::string scene;
    std::string out;
    std::string precision = "double";
    std::vector<std::string> sets;
    bool quiet = false;
    bool force = false;
    std::string backend = "reference";  // reference | fast
};
int run_command(const RunArgs& a);

int keys_command(bool markdown);

struct BenchArgs {
    std::string bench_case = "hertz-chain";
    long long n = 100;
    long long steps = 100000;
    double dt = 0;  // 0: the case's default
    std::string precision = "double";
    bool json = false;
    int repeat = 3;                  // timed repetitions from the initial state; the median is reported
    std::string backend = "reference";  // reference | fast: the backend of the timed run loop
    std::vector<std::string> sets;   // scene overrides KEY=VALUE applied after the case's own
};
int bench_command(const BenchArgs& a);

struct AuditArgs {
    LawArgs law{"particle-particle", "on", "float128", "", {}};
    std::string input;
    double tolerance = 1e-6;
    double floor = 1e-3;
    std::string json;
};
int audit_command(const AuditArgs& a);

} // namespace shockchain::cli
