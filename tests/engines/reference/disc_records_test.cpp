// The pair loop reads the discs through per-thread rings of records
// (engines/reference/disc_records.hpp); a record must hold exactly its disc's
// numbers, in the fields' order, whatever the copy's start and however the
// ring has wrapped.
#include <catch2/catch.hpp>

#include "engines/reference/disc_records.hpp"

using namespace soilbin;
using reference::DiscRecords;

namespace {

Discs numbered_discs(std::size_t n) {
    Discs d;
    for (std::size_t k = 0; k < n; ++k) {
        const double a = static_cast<double>(k);
        d.x_m.push_back(0.001 * a + 0.125);
        d.y_m.push_back(-0.002 * a);
        d.vx_m_per_s.push_back(1.0 / (a + 3.0));
        d.vy_m_per_s.push_back(-1.0 / (a + 7.0));
        d.w_rad_per_s.push_back(a * a);
        d.r_m.push_back(0.0035 + 1e-6 * a);
    }
    return d;
}

void require_records(const DiscRecords& ring, const Discs& d, std::size_t first, std::size_t end) {
    for (std::size_t k = first; k < end; ++k) {
        INFO("disc " << k);
        const double* f = ring[k].field;
        CHECK(f[reference::kX] == d.x_m[k]);
        CHECK(f[reference::kY] == d.y_m[k]);
        CHECK(f[reference::kVx] == d.vx_m_per_s[k]);
        CHECK(f[reference::kVy] == d.vy_m_per_s[k]);
        CHECK(f[reference::kW] == d.w_rad_per_s[k]);
        CHECK(f[reference::kR] == d.r_m[k]);
    }
}

}  // namespace

TEST_CASE("a disc ring's records hold their discs' numbers across odd starts and wrap-around", "[reference]") {
    const Discs d = numbered_discs(100);
    DiscRecords ring;
    ring.reserve(40);                               // 64 slots
    reference::copy_disc_records(d, 13, 60, ring);  // starts off a multiple of eight, ends off one
    require_records(ring, d, 13, 60);
    reference::copy_disc_records(d, 60, 61, ring);  // one disc
    reference::copy_disc_records(d, 61, 90, ring);  // on past the ring's end: slots 61-63, then 0-25 again
    require_records(ring, d, 26, 90);
    reference::copy_disc_records(d, 90, 90, ring);  // nothing
    require_records(ring, d, 26, 90);
}
