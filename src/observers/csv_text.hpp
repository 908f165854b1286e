#pragma once
// Building CSV text: one fixed number format everywhere, so that the same run
// always gives the same bytes.
#include <cstdio>
#include <string>

namespace soilbin {

class CsvText {
public:
    CsvText& field(double value) {
        char buffer[32];
        std::snprintf(buffer, sizeof buffer, "%.10g", value);
        return raw(buffer);
    }
    CsvText& field(long long value) { return raw(std::to_string(value)); }
    CsvText& field(unsigned long long value) { return raw(std::to_string(value)); }
    CsvText& field(const std::string& text) { return raw(text); }
    CsvText& end_row() {
        text_ += '\n';
        first_ = true;
        return *this;
    }
    const std::string& str() const { return text_; }

private:
    CsvText& raw(const std::string& s) {
        if (!first_) text_ += ',';
        text_ += s;
        first_ = false;
        return *this;
    }
    std::string text_;
    bool first_ = true;
};

}  // namespace soilbin
