// The threads' disc ranges move towards equal work (engines/reference/thread_split.hpp).
#include <catch2/catch.hpp>

#include "engines/reference/thread_split.hpp"

using soilbin::reference::ThreadSplit;

TEST_CASE("a thread split starts even and moves half way to equal work", "[threads]") {
    ThreadSplit split;
    split.reset(2, 1000);
    CHECK(split.first(0) == 0);
    CHECK(split.first(1) == 500);
    CHECK(split.first(2) == 1000);

    split.rebalance({1.0, 1.0});  // balanced: stays
    CHECK(split.first(1) == 500);

    // Thread 1's discs cost 3x: equal work is at 500 + (2 - 1) / (3 / 500) = 666.7;
    // half way from 500 is 583.
    split.rebalance({1.0, 3.0});
    CHECK(split.first(1) == 583);
    CHECK(split.first(2) == 1000);
}

TEST_CASE("a thread split keeps every range in order and non-empty", "[threads]") {
    ThreadSplit split;
    split.reset(3, 9);
    for (int step = 0; step < 20; ++step) split.rebalance({0.0, 0.0, 1.0});  // all the work in the last range
    CHECK(split.first(0) == 0);
    CHECK(split.first(1) >= 1);
    CHECK(split.first(2) > split.first(1));
    CHECK(split.first(2) <= 8);
    CHECK(split.first(3) == 9);
    CHECK(split.first(2) > 6);  // it moved towards the expensive end
}

TEST_CASE("a thread split with fewer discs than threads leaves the spare ranges empty", "[threads]") {
    ThreadSplit split;
    split.reset(3, 2);
    split.rebalance({1.0, 0.0, 2.0});
    CHECK(split.first(0) == 0);
    CHECK(split.first(1) == 0);
    CHECK(split.first(2) == 1);
    CHECK(split.first(3) == 2);
}
