#include <cmath>
#include <stdexcept>
#include <string>

#include <libfccp/csv.h>

#include "packing/packing.hpp"
#include "scenario/load_scenario.hpp"

namespace soilbin {

Discs file_packing(const Scenario& s) {
    const std::string path = s.packing.file.string();
    Discs discs;
    try {
        io::CSVReader<7, io::trim_chars<' ', '\t'>, io::no_quote_escape<','>, io::throw_on_overflow,
                      io::single_and_empty_line_comment<'#'>>
            in(path);
        in.read_header(io::ignore_extra_column | io::ignore_missing_column, "x_m", "y_m", "r_m", "vx_m_per_s",
                       "vy_m_per_s", "w_rad_per_s", "prescribed");
        for (const char* column : {"x_m", "y_m", "r_m"})
            if (!in.has_column(column))
                throw ScenarioError({path + ": the packing file has no column '" + column + "'"});
        double x = 0, y = 0, r = 0, vx = 0, vy = 0, w = 0;
        int prescribed = 0;
        while (in.read_row(x, y, r, vx, vy, w, prescribed)) {
            int type = -1;
            for (std::size_t t = 0; t < s.packing.diameters_m.size(); ++t)
                if (std::fabs(2.0 * r - s.packing.diameters_m[t]) < 2e-9) type = static_cast<int>(t);
            if (type < 0)
                throw ScenarioError({path + ":" + std::to_string(in.get_file_line()) + ": r_m = " + std::to_string(r) +
                                     " m is not half of any packing.diameters_m"});
            discs.add({x, y}, r, s.packing.masses_kg[type], static_cast<std::uint8_t>(type));
            discs.vx_m_per_s.back() = vx;
            discs.vy_m_per_s.back() = vy;
            discs.w_rad_per_s.back() = w;
            discs.prescribed.back() = prescribed != 0 ? 1 : 0;
            vx = vy = w = 0.0;
            prescribed = 0;
        }
    } catch (const io::error::base& e) {
        throw ScenarioError({std::string("packing file: ") + e.what()});
    }
    if (discs.size() == 0) throw ScenarioError({path + ": packing file holds no discs"});
    return discs;
}

}  // namespace soilbin
