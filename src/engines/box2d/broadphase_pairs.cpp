#include "engines/box2d/broadphase_pairs.hpp"

#include <type_traits>
#include <utility>

#include "engines/box2d/fixture_tags.hpp"

namespace soilbin::box2d {

void BroadphasePairs::attach(const b2World& world, const std::vector<b2Body*>& disc_bodies) {
    broad_phase_ = &world.GetContactManager().m_broadPhase;
    // Box2D 2.4.1 keeps a fixture's proxies to itself, but hands out the
    // proxy's AABB, the first member of the standard-layout b2FixtureProxy,
    // whose address is therefore the proxy's.
    static_assert(std::is_standard_layout_v<b2FixtureProxy>);
    proxy_.clear();
    for (b2Body* body : disc_bodies) {
        const b2Fixture* fixture = body->GetFixtureList();
        proxy_.push_back(reinterpret_cast<const b2FixtureProxy*>(&fixture->GetAABB(0))->proxyId);
    }
}

bool BroadphasePairs::ShouldCollide(b2Fixture* a, b2Fixture* b) {
    if (part_of(a) != Part::disc || part_of(b) != Part::disc) return true;
    auto i = static_cast<std::int32_t>(index_of(a)), j = static_cast<std::int32_t>(index_of(b));
    if (i > j) std::swap(i, j);
    if (!listed_ || !listed_->holds(i, j)) reported_.push_back({i, j, -1, 0.0});
    return false;
}

}  // namespace soilbin::box2d
