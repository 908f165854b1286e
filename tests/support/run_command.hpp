#pragma once
// Runs the built `soilbin` binary as a user would, capturing its exit code and output.
#include <sys/wait.h>
#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

namespace soilbin::testing {

struct CommandResult {
    int exit_code = -1;
    std::string output;  // stdout and stderr together
};

// `prefix` goes before the binary: a command that runs it (e.g. timeout).
inline CommandResult run_soilbin(const std::string& arguments, const std::string& prefix = "") {
    const std::string command =
        std::string("cd ") + SOILBIN_SOURCE_DIR + " && " + prefix + SOILBIN_BINARY + " " + arguments + " 2>&1";
    CommandResult result;
    FILE* pipe = popen(command.c_str(), "r");
    std::array<char, 4096> buffer{};
    while (fgets(buffer.data(), buffer.size(), pipe)) result.output += buffer.data();
    const int status = pclose(pipe);
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return result;
}

inline std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// A summary.json less what describes the process rather than the run: its
// wall times and speed, its threads, the engine's own bookkeeping (list
// rebuilds, the threads' split of the discs).
inline nlohmann::json summary_physics(const std::string& summary_file) {
    nlohmann::json s = nlohmann::json::parse(read_text(summary_file));
    for (const char* key : {"wall_time_s", "particle_steps_per_second", "threads", "engine_details"}) s.erase(key);
    s["packing"].erase("settle_wall_time_s");
    return s;
}

}  // namespace soilbin::testing
