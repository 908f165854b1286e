#pragma once
// Runs the built `soilbin` binary as a user would, capturing its exit code and output.
#include <sys/wait.h>
#include <array>
#include <cstdio>
#include <cstdlib>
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

// Runs `soilbin ARGUMENTS` in a process group of its own and kills the whole
// group (kill -9) `delay_s` after a file matching `pattern` (a shell glob)
// appears, or not at all if the command ends first; returns std::system's
// status (non-zero when the kill landed).
inline int run_soilbin_killed_after(const std::string& arguments, const std::string& pattern, double delay_s) {
    const std::string command = std::string("cd ") + SOILBIN_SOURCE_DIR + " && (setsid " + SOILBIN_BINARY + " " +
                                arguments + " > /dev/null 2>&1 & pid=$!; until ls " + pattern +
                                " > /dev/null 2>&1 || ! kill -0 $pid 2> /dev/null; do sleep 0.002; done; sleep " +
                                std::to_string(delay_s) + "; kill -9 -$pid 2> /dev/null; wait $pid)";
    return std::system(command.c_str());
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
