#pragma once
// Per-bond state in flat arrays (section 2.3): which pairs were joined in the
// special cycle, and how and when each bond ended. Parameters live in
// LawParams; the law itself in contact_law.hpp.
//
// Each bond also carries its tangential spring e_s (eq. 4) as it stood when
// the World last changed hands between engines: at installation, the friction
// spring the settled contact held. An engine keeps the live spring in its own
// pair storage, reads this one when it takes the World and writes it back
// when it gives the World up, so a bed bonded at rest stays at rest.
#include <array>
#include <cstdint>
#include <vector>

#include "bonds/failure_mode.hpp"

namespace soilbin::bonds {

class BondTable {
public:
    // Joins discs i < j, with the contact's tangential spring e_s (N, along
    // the tangent of the pair seen from i to j); returns the bond's index.
    std::int32_t install(std::int32_t i, std::int32_t j, double shear_spring_N = 0.0);
    void record_failure(std::int32_t bond, FailureMode mode, double time_s);

    std::size_t size() const { return i_.size(); }
    bool intact(std::int32_t bond) const { return mode_[bond] == FailureMode::none; }
    std::int32_t first(std::int32_t bond) const { return i_[bond]; }
    std::int32_t second(std::int32_t bond) const { return j_[bond]; }
    FailureMode mode(std::int32_t bond) const { return mode_[bond]; }
    const FailureMode* modes() const { return mode_.data(); }  // by bond
    double failure_time_s(std::int32_t bond) const { return failure_time_s_[bond]; }
    double shear_spring_N(std::int32_t bond) const { return shear_spring_N_[bond]; }
    void set_shear_spring_N(std::int32_t bond, double es_N) { shear_spring_N_[bond] = es_N; }

    std::size_t intact_count() const { return size() - broken_total(); }
    std::size_t broken_count(FailureMode mode) const { return broken_[static_cast<int>(mode)]; }
    std::size_t broken_total() const;
    // Simulated time of the first failure, or a negative value if none yet.
    double first_failure_time_s() const { return first_failure_time_s_; }

private:
    std::vector<std::int32_t> i_, j_;
    std::vector<FailureMode> mode_;
    std::vector<double> failure_time_s_;
    std::vector<double> shear_spring_N_;
    std::array<std::size_t, kFailureModeCount> broken_{};
    double first_failure_time_s_ = -1.0;
};

}  // namespace soilbin::bonds
