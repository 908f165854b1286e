#pragma once
// Runs the built `soilbin` binary as a user would, capturing its exit code and output.
#include <sys/wait.h>
#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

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

}  // namespace soilbin::testing
