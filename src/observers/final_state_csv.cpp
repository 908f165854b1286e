#include "observers/final_state_csv.hpp"

#include "observers/csv_text.hpp"

namespace soilbin {

std::string particles_csv(const Discs& d) {
    CsvText csv;
    for (const char* name :
         {"id", "type", "x_m", "y_m", "r_m", "m_kg", "vx_m_per_s", "vy_m_per_s", "w_rad_per_s", "angle_rad"})
        csv.field(std::string(name));
    csv.end_row();
    for (std::size_t k = 0; k < d.size(); ++k) {
        csv.field(static_cast<unsigned long long>(k)).field(static_cast<unsigned long long>(d.type[k]));
        csv.field(d.x_m[k]).field(d.y_m[k]).field(d.r_m[k]).field(d.m_kg[k]);
        csv.field(d.vx_m_per_s[k]).field(d.vy_m_per_s[k]).field(d.w_rad_per_s[k]).field(d.angle_rad[k]).end_row();
    }
    return csv.str();
}

std::string bonds_csv(const bonds::BondTable& b) {
    CsvText csv;
    for (const char* name : {"bond", "i", "j", "state", "failure_mode", "failure_time_s"}) csv.field(std::string(name));
    csv.end_row();
    for (std::size_t k = 0; k < b.size(); ++k) {
        const auto id = static_cast<std::int32_t>(k);
        csv.field(static_cast<unsigned long long>(k));
        csv.field(static_cast<long long>(b.first(id))).field(static_cast<long long>(b.second(id)));
        csv.field(std::string(b.intact(id) ? "intact" : "broken"));
        csv.field(std::string(bonds::failure_mode_name(b.mode(id))));
        if (b.intact(id))
            csv.field(std::string());
        else
            csv.field(b.failure_time_s(id));
        csv.end_row();
    }
    return csv.str();
}

}  // namespace soilbin
