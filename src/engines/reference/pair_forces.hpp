#pragma once
// What the law gave a pair, as its discs' sums take it (bonds::add_pair_side,
// bonds/pair_side_load.hpp): the contact normal, the two scalar forces
// and the two dashpots that acted. A pair that adds nothing has all four
// forces and dashpots zero, so that adding it changes no bit.
//
// PairRing keeps a thread's recent pairs: pair p in slot p mod its size, the
// window the sweep's discs reach (pair_incidence.hpp), so that the values stay
// in cache; one more slot, always zero, stands for "no pair". PairForces, one
// array per field, holds the pairs that cross from one thread to another.
#include <algorithm>
#include <bit>
#include <cstddef>
#include <vector>

#include "engines/reference/resize_with_room.hpp"

namespace soilbin::reference {

struct PairForces {
    std::vector<double> nx, ny;                    // contact normal, i towards j
    std::vector<double> fn_N, fs_N;                // as bonds::PairForce
    std::vector<double> cn_Ns_per_m, cs_Ns_per_m;  // the dashpots that acted
    // Room for n pairs (written before they are read).
    void resize(std::size_t n) {
        for (auto* v : {&nx, &ny, &fn_N, &fs_N, &cn_Ns_per_m, &cs_Ns_per_m}) resize_with_room(*v, n);
    }
};

// A pair's forces in one 64-byte record, so that a disc's sum fetches a pair
// with a load or two; eight such records turned round (gather6 in
// record_rows.hpp) give eight discs' sums their rows side by side
// (pair_sums.cpp).
enum PairField { kNx, kNy, kFn, kFs, kCn, kCs, kPairFields };
struct alignas(64) PairRecord {
    double field[8];  // a PairField's value (as PairForces), two spare
};

class PairRing {
public:
    // Room for `window` consecutive pairs (a power of two at least that many slots).
    void reserve(std::size_t window) {
        const std::size_t size = std::bit_ceil(std::max<std::size_t>(window, 1));
        if (size + 1 != records_.size()) {
            records_.assign(size + 1, PairRecord{});
            mask_ = size - 1;
        }
    }
    std::size_t size() const { return mask_ + 1; }
    std::size_t slot(std::size_t p) const { return p & mask_; }  // slot size() stays zero
    PairRecord& operator[](std::size_t slot) { return records_[slot]; }
    const PairRecord& operator[](std::size_t slot) const { return records_[slot]; }

private:
    std::vector<PairRecord> records_;
    std::size_t mask_ = 0;
};

}  // namespace soilbin::reference
