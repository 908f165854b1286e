#pragma once
// The disc pairs found by Box2D's broad phase, without a Box2D contact for
// each. Box2D's broad phase queries every proxy it re-inserts into its tree
// (one that left its fat AABB) against the tree and reports each pair whose
// fat AABBs overlap; this contact filter notes the disc pairs among those and
// refuses them, so that Box2D builds no contact, runs no narrow phase and
// calls no listener for them. Disc-wall and disc-tool pairs pass on to
// Box2D's contacts. A noted pair is held while the broad phase's own test
// (TestOverlap on the fat AABBs, the one Box2D's contact manager runs before
// it destroys a contact) says the pair overlaps, so the pairs held are exactly
// the disc pairs whose fat AABBs overlap (a test checks them against every
// pair).
#include <box2d/box2d.h>

#include <cstdint>
#include <vector>

#include "engines/box2d/disc_pair_list.hpp"

namespace soilbin::box2d {

class BroadphasePairs final : public b2ContactFilter {
public:
    // The broad-phase proxies of the disc bodies' fixtures (one circle each).
    void attach(const b2World& world, const std::vector<b2Body*>& disc_bodies);

    // Box2D's callback for each new pair: notes the disc pairs not listed yet.
    bool ShouldCollide(b2Fixture* a, b2Fixture* b) override;

    // Whether the fat AABBs of discs i and j overlap now.
    bool overlap(std::int32_t i, std::int32_t j) const {
        return broad_phase_->TestOverlap(proxy_[static_cast<std::size_t>(i)], proxy_[static_cast<std::size_t>(j)]);
    }

    // The list the filter checks new pairs against (it is kept elsewhere).
    void watch(const DiscPairList* listed) { listed_ = listed; }
    // The disc pairs reported since the last call, not listed when reported.
    std::vector<DiscPairList::Pair>& reported() { return reported_; }

private:
    const b2BroadPhase* broad_phase_ = nullptr;
    std::vector<std::int32_t> proxy_;  // by disc
    const DiscPairList* listed_ = nullptr;
    std::vector<DiscPairList::Pair> reported_;
};

}  // namespace soilbin::box2d
