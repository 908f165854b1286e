#include "bonds/bond_table.hpp"

#include <cmath>
#include <numeric>
#include <stdexcept>

namespace soilbin::bonds {

std::int32_t BondTable::install(std::int32_t i, std::int32_t j, double shear_spring_N) {
    if (i >= j) throw std::logic_error("BondTable::install expects i < j");
    i_.push_back(i);
    j_.push_back(j);
    mode_.push_back(FailureMode::none);
    failure_time_s_.push_back(NAN);
    shear_spring_N_.push_back(shear_spring_N);
    return static_cast<std::int32_t>(i_.size() - 1);
}

void BondTable::record_failure(std::int32_t bond, FailureMode mode, double time_s) {
    if (mode == FailureMode::none || !intact(bond)) throw std::logic_error("bond failure recorded twice");
    mode_[bond] = mode;
    failure_time_s_[bond] = time_s;
    ++broken_[static_cast<int>(mode)];
    // The earliest, in whatever order the failures are recorded (a checkpoint restores them by bond).
    if (first_failure_time_s_ < 0.0 || time_s < first_failure_time_s_) first_failure_time_s_ = time_s;
}

std::size_t BondTable::broken_total() const {
    return std::accumulate(broken_.begin() + 1, broken_.end(), std::size_t{0});
}

}  // namespace soilbin::bonds
