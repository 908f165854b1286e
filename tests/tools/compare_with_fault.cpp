// soilbin compare --seeds with a fault put into the hybrid that no scenario
// key can make: torques converted by the length factor once instead of twice
// (the classic slip of a unit change). docs/box2d-engine.md shows what the
// comparison says of it on the paper's bins. Not part of make test.
//
//   soilbin_compare_fault SCENARIO.toml OUT_DIR [SEEDS] [THREADS] [--set K=V]...
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include "compare/compare_ensembles.hpp"
#include "engines/box2d/box2d_engine.hpp"
#include "scenario/load_scenario.hpp"

using namespace soilbin;

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: %s SCENARIO.toml OUT_DIR [SEEDS] [THREADS] [--set K=V]...\n", argv[0]);
        return 2;
    }
    try {
        std::vector<std::string> overrides;
        for (int k = 5; k + 1 < argc; k += 2)
            if (std::string(argv[k]) == "--set") overrides.push_back(argv[k + 1]);
        const Scenario s = load_scenario(argv[1], overrides);
        CompareOptions options;
        options.out_dir = argv[2];
        options.threads = argc > 4 ? std::atoi(argv[4]) : 2;
        options.show_progress = false;
        EnsembleOptions ensemble;
        ensemble.reference_members = argc > 3 ? std::atoi(argv[3]) : 4;
        const CompareResult r =
            compare_ensembles(s, s, options, ensemble, [](const Scenario& sc, World w) -> std::unique_ptr<Engine> {
                box2d::UnitScale scale = box2d::UnitScale::for_length(sc.box2d.units_per_m, -0.5 * sc.bin.depth_m);
                scale.torque_per_Nm = scale.length_per_m;
                return std::make_unique<box2d::Box2dEngine>(sc, std::move(w), scale);
            });
        for (const auto& st : r.report["statistics"])
            std::printf("%-44s %s\n", st["name"].get<std::string>().c_str(), st["verdict"].get<std::string>().c_str());
        std::printf("%s: %s\n", s.name.c_str(), r.pass ? "PASS" : "FAIL");
        return r.pass ? 0 : 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "soilbin_compare_fault: %s\n", e.what());
        return 2;
    }
}
