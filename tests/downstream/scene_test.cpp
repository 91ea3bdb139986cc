// shockchain::scene from an installed prefix: a scene given as TOML text gives the law that make_pair()
// gives for the same materials, bit for bit (the same decimal texts formed in double by the same code).
#include <shockchain/pairs.hpp>
#include <shockchain/scene.hpp>
#include <shockchain/scene_law.hpp>

#include <cstdio>

int main()
{
    using namespace shockchain;
    const Scene sc = Scene::from_toml("[chain]\ndiameter_m = 100e-6\n[contact]\nc2 = 1.5\n", "downstream");
    const ContactLaw<double> from_scene = scene_law<double>(sc, PairType::wall_particle);
    LawOptions<double> o;
    o.c2 = 1.5;
    const ContactLaw<double> direct(
        make_pair(PairType::wall_particle, paper_aluminium<double>(), paper_steel<double>(), 50e-6, o));
    ContactHistory<double> a, b;
    int failures = 0;
    for (const double h : {1e-7, 5e-7, 4e-7, 1e-7}) {
        const double Fa = update(from_scene, a, h), Fb = update(direct, b, h);
        if (Fa != Fb || a.regime != b.regime) ++failures;
        std::printf("h = %g m: scene %.17g N, make_pair %.17g N\n", h, Fa, Fb);
    }
    bool rejected = false;
    try {
        Scene bad;
        bad.set("contact.c2=-1");
    } catch (const InputError& e) {
        rejected = true;
        std::printf("rejected: %s\n", e.what());
    }
    if (!rejected) ++failures;
    std::printf("%s: %d failure(s)\n", failures ? "FAIL" : "PASS", failures);
    return failures ? 1 : 0;
}
