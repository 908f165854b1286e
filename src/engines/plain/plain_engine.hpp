#pragma once
// The model as a reader meets it: one DEM step of the paper, written plainly,
// in double precision, with no threads and no vector lanes. Each step:
//   1. each disc's load starts from gravity (and, while settling, damping to ground);
//   2. every disc pair that is bonded or touching, in ascending (i, j) order,
//      goes through the shared law (bonds/: eqs. 1-10) into both discs' loads;
//   3. each disc against the bin's walls, then against each tool (eqs. 2, 4, 10);
//   4. each disc's velocity from its load, its own dashpots implicit
//      (bonds/implicit_damping.hpp), then its place: v += dt F / m, x += dt v;
//   5. the tools to their next pose (motion/), with the work they did.
// So each disc sums its load in one order: its body load, its pairs by the
// other disc's index, its walls, its tools. That order is the definition of a
// step; the fast engine keeps it, and the two give the same bits.
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "bonds/contact_law.hpp"
#include "engines/common/disc_loads.hpp"
#include "engines/engine.hpp"

namespace soilbin::plain {

class PlainEngine final : public Engine {
public:
    PlainEngine(const Scenario& scenario, World world);

    std::string_view name() const override { return "plain"; }
    void step() override;
    World& world() override { return world_; }
    const World& world() const override { return world_; }
    void keep_disc_loads(bool keep) override { keeps_disc_loads_ = keep; }
    nlohmann::json details() const override;
    void set_controls(const StepControls& controls) override;
    std::vector<PairSpring> pair_springs() const override;
    World take_world() override;
    std::optional<ContactHistory> contact_history() const override;
    void restore_contact_history(const ContactHistory& history) override;

private:
    // The pairs (i, j > i) that may act this step: those whose discs may touch
    // (close_pairs_above) and every intact bond's pair however far it has
    // stretched; each i's j ascending.
    std::vector<std::vector<std::int32_t>> candidate_pairs() const;

    const Scenario& scenario_;
    World world_;
    StepControls controls_;
    ContactLaws laws_;  // disc-disc, disc-wall and disc-tool
    DiscLoads loads_;
    bool keeps_disc_loads_ = true;
    std::unordered_map<std::uint64_t, std::int32_t> bond_of_;  // pair_key(i, j) -> its bond
    // The tangential spring e_s of each pair that has one (absent: zero), and of
    // each disc against each wall and each tool, [surface][disc].
    std::unordered_map<std::uint64_t, double> pair_es_;
    std::vector<std::vector<double>> wall_es_, tool_es_;
};

}  // namespace soilbin::plain
