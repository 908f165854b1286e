#pragma once
// Results are written whole: to a temporary name beside the target, then
// renamed over it, so an interrupted run never leaves a truncated file.
#include <filesystem>
#include <string_view>

namespace soilbin {

void write_file_atomically(const std::filesystem::path& path, std::string_view contents);

}  // namespace soilbin
