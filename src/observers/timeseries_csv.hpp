#pragma once
// timeseries.csv: one row per output interval with the bond counts by mode,
// contacts, kinetic energy and each tool's force, moment and offset.
#include <vector>

#include "observers/csv_text.hpp"
#include "state/world.hpp"

namespace soilbin {

class TimeseriesRecorder {
public:
    explicit TimeseriesRecorder(const World& world);
    void sample(const World& world);
    const std::string& csv() const { return text_.str(); }
    double peak_kinetic_energy_J() const { return peak_ke_J_; }
    double last_kinetic_energy_J() const { return last_ke_J_; }
    std::size_t rows() const { return rows_; }
    const std::vector<double>& times_s() const { return times_s_; }
    const std::vector<double>& kinetic_energies_J() const { return ke_J_; }

private:
    std::vector<double> times_s_, ke_J_;
    CsvText text_;
    std::size_t rows_ = 0;
    double peak_ke_J_ = 0.0, last_ke_J_ = 0.0;
};

}  // namespace soilbin
