#pragma once
// A text's fingerprint as 16 hex digits: FNV-1a, 64 bits, the same on every
// build and machine (std::hash is not). Names what a saved bed or a
// checkpoint was made from.
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace soilbin {

inline std::string text_hash(std::string_view text) {
    std::uint64_t h = 14695981039346656037ull;
    for (const unsigned char c : text) h = (h ^ c) * 1099511628211ull;
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
    return hex;
}

}  // namespace soilbin
