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
    // A text that may hold commas or quotes (a list value such as [0.5,0.5]), quoted as RFC 4180 has it.
    CsvText& quoted_field(const std::string& text) {
        if (text.find_first_of(",\"\n") == std::string::npos) return raw(text);
        std::string q = "\"";
        for (const char c : text) q += c == '"' ? std::string("\"\"") : std::string(1, c);
        return raw(q + "\"");
    }
    CsvText& end_row() {
        text_ += '\n';
        first_ = true;
        return *this;
    }
    const std::string& str() const { return text_; }
    // Whole rows written before (a checkpoint's), to go on after.
    void assign_rows(std::string rows) {
        text_ = std::move(rows);
        first_ = true;
    }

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
