#pragma once
// A text's fingerprint as 16 hex digits: FNV-1a, 64 bits, the same on every
// build and machine (std::hash is not). Names what a saved bed or a
// checkpoint was made from; fnv1a64 the number itself (a checkpoint's checksum).
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace soilbin {

inline std::uint64_t fnv1a64(std::string_view bytes) {
    std::uint64_t h = 14695981039346656037ull;
    for (const unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
    return h;
}

inline std::string text_hash(std::string_view text) {
    const std::uint64_t h = fnv1a64(text);
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
    return hex;
}

}  // namespace soilbin
