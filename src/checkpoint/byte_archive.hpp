#pragma once
// The binary layer of checkpoint.bin (run_checkpoint.hpp): values and arrays
// in the machine's byte order (little-endian: checked), each array and text
// after its length. A reader that runs out throws, naming the file, rather
// than reading past the end (std::invalid_argument: bad input).
#include <bit>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace soilbin {

static_assert(std::endian::native == std::endian::little, "checkpoint.bin is little-endian; add byte swapping here");

class ByteWriter {
public:
    template <class T>
    void put(const T& value) {
        static_assert(std::is_trivially_copyable_v<T>);
        bytes_.append(reinterpret_cast<const char*>(&value), sizeof(T));
    }
    template <class T>
    void put(const std::vector<T>& values) {
        static_assert(std::is_trivially_copyable_v<T>);
        put(static_cast<std::uint64_t>(values.size()));
        if (!values.empty()) bytes_.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
    }
    void put(const std::string& text) {
        put(static_cast<std::uint64_t>(text.size()));
        bytes_ += text;
    }
    const std::string& bytes() const { return bytes_; }
    std::string take() { return std::move(bytes_); }

private:
    std::string bytes_;
};

class ByteReader {
public:
    // `source` names the bytes in messages (the file).
    ByteReader(std::string_view bytes, std::string source) : bytes_(bytes), source_(std::move(source)) {}

    template <class T>
    void get(T& value) {
        static_assert(std::is_trivially_copyable_v<T>);
        take(&value, sizeof(T));
    }
    template <class T>
    void get(std::vector<T>& values) {
        static_assert(std::is_trivially_copyable_v<T>);
        const std::uint64_t n = length(sizeof(T));
        values.resize(n);
        take(values.data(), n * sizeof(T));
    }
    void get(std::string& text) {
        const std::uint64_t n = length(1);
        text.assign(bytes_.data() + at_, n);
        at_ += n;
    }
    template <class T>
    T get() {
        T value{};
        get(value);
        return value;
    }
    bool at_end() const { return at_ == bytes_.size(); }
    const std::string& source() const { return source_; }

private:
    [[noreturn]] void cut_short() const {
        throw std::invalid_argument(source_ + ": cut short at byte " + std::to_string(at_) + " of " +
                                    std::to_string(bytes_.size()) + " (a damaged or partly copied file)");
    }
    // A length that the bytes left can hold, for items of `item_bytes` each.
    std::uint64_t length(std::size_t item_bytes) {
        std::uint64_t n = 0;
        take(&n, sizeof n);
        if (n > (bytes_.size() - at_) / item_bytes) cut_short();
        return n;
    }
    void take(void* out, std::size_t n) {
        if (n == 0) return;  // an empty vector's data() may be null, which memcpy may not be given
        if (bytes_.size() - at_ < n) cut_short();
        std::memcpy(out, bytes_.data() + at_, n);
        at_ += n;
    }
    std::string_view bytes_;
    std::string source_;
    std::size_t at_ = 0;
};

}  // namespace soilbin
