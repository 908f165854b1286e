// libFuzzer target: the scenario loader with --set overrides
// (docs/reliability.md). The input is TOML text; the lines after a line
// "#--set" are overrides, one per line, as --set takes them. Any input must
// load or be refused with a ScenarioError: anything else (another
// exception, a crash, a sanitizer report, a hang) is a bug.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "scenario/derived.hpp"
#include "scenario/load_scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string input(reinterpret_cast<const char*>(data), size);
    const std::string marker = "\n#--set\n";
    const std::size_t split = input.find(marker);
    const std::string toml = input.substr(0, split);
    std::vector<std::string> overrides;
    if (split != std::string::npos) {
        std::size_t at = split + marker.size();
        while (at < input.size()) {
            const std::size_t end = std::min(input.find('\n', at), input.size());
            overrides.push_back(input.substr(at, end - at));
            at = end + 1;
        }
    }
    try {
        const soilbin::Scenario s =
            soilbin::load_scenario_from_string(toml, "/tmp/soilbin-fuzz/scenario.toml", overrides);
        (void)soilbin::time_step_bounds(s);  // what `info` derives from a loaded scenario
        (void)soilbin::dashpots(s);
        (void)soilbin::run_steps(s);
    } catch (const soilbin::ScenarioError&) {}
    return 0;
}
