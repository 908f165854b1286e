// libFuzzer target: the packing CSV reader (docs/reliability.md). The input
// is a packing file's text, read as a paper scenario's packing.file: it
// must give discs or be refused with a ScenarioError; anything else (another
// exception, a crash, a sanitizer report, a hang) is a bug.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

#include "packing/packing.hpp"
#include "scenario/load_scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const std::string path = "/tmp/soilbin-fuzz-packing-" + std::to_string(getpid()) + ".csv";
    {
        std::ofstream out(path, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    }
    soilbin::Scenario s;
    s.bin.width_m = 1.6;
    s.bin.depth_m = 0.4;
    s.packing.kind = soilbin::PackingKind::file;
    s.packing.file = path;
    s.packing.diameters_m = {0.008, 0.007};
    s.packing.masses_kg = {0.0302, 0.0230};
    try {
        (void)soilbin::file_packing(s);
    } catch (const soilbin::ScenarioError&) {}
    return 0;
}
