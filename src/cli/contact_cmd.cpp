/// \file
/// `shockchain contact`: the composed law along a prescribed overlap path, as CSV (the table and its CSV
/// are the library's, src/shockchain/contact_table.hpp).
#include "cli/commands.hpp"

#include "shockchain/contact_table.hpp"
#include "shockchain/io.hpp"
#include "shockchain/scene_law.hpp"

#include <iostream>

namespace shockchain::cli {

Scene law_scene(const LawArgs& a) { return shockchain::law_scene(a.scene, a.sets, a.adhesion); }

int contact_command(const ContactArgs& a)
{
    const Scene sc = law_scene(a.law);
    const PairType type = parse_pair_type(a.law.pair);
    const std::vector<std::string> path = read_path_values(a.path);
    const std::string csv = with_precision(a.law.precision, [&](auto tag) {
        using S = typename decltype(tag)::type;
        return contact_csv(contact_table<S>(sc, type, path), a.digits);
    });
    if (a.out.empty()) std::cout << csv;
    else atomic_write(a.out, csv);
    return exit_ok;
}

} // namespace shockchain::cli
