#pragma once
// Results are written whole: to a temporary name beside the target, then
// renamed over it, so an interrupted run never leaves a truncated file.
#include <filesystem>
#include <string>
#include <string_view>

namespace soilbin {

void write_file_atomically(const std::filesystem::path& path, std::string_view contents);

// A file's whole contents; throws std::runtime_error where it cannot be read.
std::string read_whole_file(const std::filesystem::path& path);

}  // namespace soilbin
