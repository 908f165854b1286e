#pragma once
// timeseries.csv: one row per output interval with the bond counts by mode,
// contacts, kinetic energy, each tool's force, moment and offset, and the
// net force and torque on each prescribed disc (the first kMaxWatchedDiscs of
// them): the load its prescribed motion holds against, as a test machine's
// load cell reads it (the teaching demos' bonded pairs).
#include <vector>

#include "checkpoint/byte_archive.hpp"
#include "observers/csv_text.hpp"
#include "state/world.hpp"

namespace soilbin {

class TimeseriesRecorder {
public:
    static constexpr std::size_t kMaxWatchedDiscs = 8;  // a packing of prescribed discs is a micro case
    explicit TimeseriesRecorder(const World& world);
    void sample(const World& world);
    const std::string& csv() const { return text_.str(); }
    double peak_kinetic_energy_J() const { return peak_ke_J_; }
    double last_kinetic_energy_J() const { return last_ke_J_; }
    std::size_t rows() const { return rows_; }
    const std::vector<double>& times_s() const { return times_s_; }
    const std::vector<double>& kinetic_energies_J() const { return ke_J_; }
    // The rows so far, for a checkpoint; restore on a recorder made from the same World.
    void save(ByteWriter& out) const;
    void restore(ByteReader& in);

private:
    std::vector<double> times_s_, ke_J_;
    std::vector<std::size_t> watched_discs_;  // prescribed discs whose force is written
    CsvText text_;
    std::size_t rows_ = 0;
    double peak_ke_J_ = 0.0, last_ke_J_ = 0.0;
};

}  // namespace soilbin
