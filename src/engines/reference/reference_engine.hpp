#pragma once
// The reference DEM kernel: double precision, Verlet neighbour list over a cell
// grid, the shared bond law, and the semi-implicit Euler update
// (v += dt F / m, then x += dt v) with each disc's own dashpot terms implicit
// (bonds/implicit_damping.hpp).
//
// Each thread sweeps a range of discs in blocks of 64: the discs the block's
// pairs reach are copied into records (disc_records.hpp), the block's pairs go
// through the law several at a time (pair_block.hpp) into the thread's ring of
// recent pairs, then each of the block's discs, whose pairs have all been
// through the law by then, sums them (pair_sums.hpp), adds its walls and tools
// and moves. Every disc's sum runs in the order of a
// plain serial loop (body, pairs by the other disc's index, walls, tools), and
// no two threads write the same number, so a run gives the same bits on any
// number of threads (docs/reference-kernel.md).
#include <atomic>
#include <memory>
#include <vector>

#include "bonds/contact_law.hpp"
#include "engines/common/disc_loads.hpp"
#include "engines/engine.hpp"
#include "engines/reference/neighbour_list.hpp"
#include "engines/reference/pair_block.hpp"
#include "engines/reference/pair_forces.hpp"
#include "engines/reference/pair_incidence.hpp"
#include "engines/reference/pair_sums.hpp"
#include "engines/reference/resize_with_room.hpp"
#include "engines/reference/rigid_neighbours.hpp"
#include "engines/reference/thread_split.hpp"

namespace soilbin::reference {

class ReferenceEngine final : public Engine {
public:
    ReferenceEngine(const Scenario& scenario, World world);

    std::string_view name() const override { return "reference"; }
    void step() override;
    World& world() override { return world_; }
    const World& world() const override { return world_; }
    nlohmann::json details() const override;
    // Writing the loads out is a stream of its own through memory, skipped
    // where not kept.
    void keep_disc_loads(bool keep) override { keeps_disc_loads_ = keep; }

    void set_controls(const StepControls& controls) override;
    std::vector<PairSpring> pair_springs() const override;
    World take_world() override;
    std::optional<ContactHistory> contact_history() const override;
    void restore_contact_history(const ContactHistory& history) override;

private:
    // A disc's contact with a tool this step, summed into the tool's load in disc order.
    struct ToolShare {
        ToolReaction reaction;
        std::uint8_t touching;
    };

    // Rebuilds the pair list (if a disc moved half the skin, or when forced)
    // and the rigid lists with it; sizes the per-step buffers.
    void update_neighbours(bool force = false);
    struct ThreadTally;
    template <class FirstOf>
    void sweep(std::size_t thread, std::size_t team, const FirstOf& first_of, ThreadTally& tally);
    void tally_block_pairs(std::size_t block_pair, std::size_t end_pair, const PairBlock& results,
                           ThreadTally& tally) const;
    void keep_pairs(const std::int32_t* pairs, std::size_t m, PairBlock& results, PairRing& ring, ThreadTally& tally);
    void add_rigid_loads(std::size_t k, LoadSum& sum);
    double move_discs(std::size_t first, std::size_t end, const BlockLoads& loads);
    template <bool KeepLoads>
    double move_discs_keeping(std::size_t first, std::size_t end, const BlockLoads& loads);
    void record_failures();
    void sum_tool_loads();
    void link_bonds_to_pairs();
    void active_pairs_changed();  // the per-pair arrays laid out again

    const Scenario& scenario_;
    World world_;
    ContactLaws laws_;       // disc-disc, disc-wall and disc-tool
    StepControls controls_;  // the scenario's own until set_controls
    double dt_s_;
    bool implicit_damping_;
    bool keeps_disc_loads_ = true;
    NeighbourList list_;
    // The largest squared move of any disc since the list's build, tallied by
    // the last step's sweep (discs move only in step()); negative before the
    // first step, when the list scans the discs itself.
    double worst_move_sq_m2_ = -1.0;
    PairIncidence incidence_;  // each disc's pairs in its sum's order
    RigidNeighbours rigid_;
    // The forces of the pairs whose discs belong to two threads (indexed by
    // pair), from the thread of the second disc, for the thread of the first.
    PairForces kept_;
    std::vector<Box> tool_boxes_;  // each tool's bounding box this step
    std::vector<std::vector<ToolShare>> tool_shares_;
    // Per thread: the failures found this step (recorded once the pair loop
    // ends) and the touching pairs counted.
    struct alignas(64) ThreadTally {  // a cache line each: the threads write theirs all step
        struct Failure {
            std::size_t pair;
            std::int32_t bond;
            bonds::FailureMode mode;
        };
        std::vector<Failure> failures;
        std::size_t touching_pairs = 0;
        double finished_s = 0.0;        // when the thread was done with the step (omp_get_wtime)
        double worst_move_sq_m2 = 0.0;  // the largest squared move of its discs since the list's build
    };
    std::vector<ThreadTally> tallies_;
    // Per thread: the last step (step_serial_) for which it has evaluated the
    // pairs reaching into its range from earlier threads' discs.
    struct alignas(64) ReadyFlag {
        std::atomic<std::uint64_t> step{0};
    };
    std::unique_ptr<ReadyFlag[]> ready_;
    std::size_t ready_threads_ = 0;
    std::uint64_t step_serial_ = 0;
    ThreadSplit split_;
    std::vector<double> busy_s_;
    // One of each per thread.
    std::vector<PairBlock> pair_blocks_;
    std::vector<PairRing> pair_rings_;
    std::vector<BlockLoads> block_loads_;
    std::vector<DiscRecords> disc_records_;
    // Tangential spring history of disc-wall and disc-tool contacts, [surface][disc].
    std::vector<std::vector<double>> wall_es_, tool_es_;
};

}  // namespace soilbin::reference
