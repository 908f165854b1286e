#include "pictures/results_files.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <libfccp/csv.h>
#include <nlohmann/json.hpp>

namespace soilbin::pictures {

namespace {

template <unsigned Columns>
using CsvReader = io::CSVReader<Columns, io::trim_chars<' ', '\t'>, io::no_quote_escape<','>, io::throw_on_overflow,
                                io::single_and_empty_line_comment<'#'>>;

std::runtime_error file_error(const std::filesystem::path& file, const std::string& what) {
    return std::runtime_error(file.string() + ": " + what);
}

void require_file(const std::filesystem::path& file) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) throw file_error(file, "no such file");
}

bonds::FailureMode mode_from_name(const std::string& name, const std::filesystem::path& file) {
    using bonds::FailureMode;
    for (const FailureMode m :
         {FailureMode::none, FailureMode::tensile, FailureMode::shear_compression, FailureMode::shear_tension})
        if (bonds::failure_mode_name(m) == name) return m;
    throw file_error(file, "unknown failure_mode '" + name + "'");
}

std::vector<std::string> split_commas(const std::string& line) {
    std::vector<std::string> fields;
    std::stringstream in(line);
    std::string field;
    while (std::getline(in, field, ',')) fields.push_back(field);
    if (!line.empty() && line.back() == ',') fields.emplace_back();
    return fields;
}

}  // namespace

DiscPositions read_particles(const std::filesystem::path& file) {
    require_file(file);
    DiscPositions discs;
    try {
        CsvReader<5> in(file.string());
        in.read_header(io::ignore_extra_column | io::ignore_missing_column, "x_m", "y_m", "r_m", "vx_m_per_s",
                       "vy_m_per_s");
        for (const char* needed : {"x_m", "y_m", "r_m"})
            if (!in.has_column(needed)) throw file_error(file, std::string("no column '") + needed + "'");
        const bool velocities = in.has_column("vx_m_per_s") && in.has_column("vy_m_per_s");
        double x = 0, y = 0, r = 0, vx = 0, vy = 0;
        while (in.read_row(x, y, r, vx, vy)) {
            discs.centre_m.push_back({x, y});
            discs.r_m.push_back(r);
            if (velocities) discs.velocity_m_per_s.push_back({vx, vy});
        }
    } catch (const io::error::base& e) {
        throw file_error(file, e.what());
    }
    return discs;
}

std::vector<SavedBond> read_bonds(const std::filesystem::path& file) {
    require_file(file);
    std::vector<SavedBond> bonds;
    try {
        CsvReader<4> in(file.string());
        in.read_header(io::ignore_extra_column, "i", "j", "failure_mode", "failure_time_s");
        long long i = 0, j = 0;
        std::string mode, failure_time;
        while (in.read_row(i, j, mode, failure_time)) {
            if (i < 0 || j < 0)
                throw file_error(file, "negative disc index on line " + std::to_string(in.get_file_line()));
            SavedBond b;
            b.i = static_cast<std::size_t>(i);
            b.j = static_cast<std::size_t>(j);
            b.mode = mode_from_name(mode, file);
            if (b.mode != bonds::FailureMode::none) b.failure_time_s = std::strtod(failure_time.c_str(), nullptr);
            bonds.push_back(b);
        }
    } catch (const io::error::base& e) {
        throw file_error(file, e.what());
    }
    return bonds;
}

std::vector<SnapshotEntry> read_snapshot_index(const std::filesystem::path& file) {
    require_file(file);
    std::ifstream in(file);
    std::vector<SnapshotEntry> entries;
    try {
        const nlohmann::json index = nlohmann::json::parse(in);
        for (const auto& s : index.at("snapshots")) {
            SnapshotEntry e;
            e.time_s = s.at("time_s").get<double>();
            e.file = s.at("file").get<std::string>();
            for (const auto& tool : s.at("tools")) {
                const auto& offset = tool.at("offset_m");
                e.tool_offsets_m.emplace_back(tool.at("name").get<std::string>(),
                                              Vec2{offset.at(0).get<double>(), offset.at(1).get<double>()});
            }
            entries.push_back(std::move(e));
        }
    } catch (const nlohmann::json::exception& e) {
        throw file_error(file, e.what());
    }
    return entries;
}

bool Timeseries::has(const std::string& name) const {
    return std::find(names.begin(), names.end(), name) != names.end();
}

const std::vector<double>& Timeseries::column(const std::string& name) const {
    const auto at = std::find(names.begin(), names.end(), name);
    if (at == names.end()) throw std::runtime_error("timeseries.csv has no column '" + name + "'");
    return columns[static_cast<std::size_t>(at - names.begin())];
}

Timeseries read_timeseries(const std::filesystem::path& file) {
    require_file(file);
    std::ifstream in(file);
    Timeseries t;
    std::string line;
    if (!std::getline(in, line)) throw file_error(file, "empty file");
    t.names = split_commas(line);
    t.columns.resize(t.names.size());
    for (int row = 2; std::getline(in, line); ++row) {
        if (line.empty()) continue;
        const std::vector<std::string> fields = split_commas(line);
        if (fields.size() != t.names.size())
            throw file_error(file, "line " + std::to_string(row) + " has " + std::to_string(fields.size()) +
                                       " fields, the header " + std::to_string(t.names.size()));
        for (std::size_t c = 0; c < fields.size(); ++c) t.columns[c].push_back(std::strtod(fields[c].c_str(), nullptr));
    }
    return t;
}

}  // namespace soilbin::pictures
