#pragma once
// A lab test's specimen and the frame it is loaded in. The specimen is the
// scenario's own soil (its packing and contact tables) packed, settled and
// bonded in a mould of the specimen's size: the scenario's bin, through the
// same preparation as a soil-bin run (simulation/prepare_packing.hpp). It is
// then taken out of the mould and loaded between rigid platens, which are
// tools, in a frame whose walls lie far from it.
#include <string>
#include <string_view>
#include <vector>

#include "geometry/box.hpp"
#include "observers/progress.hpp"
#include "scenario/scenario.hpp"
#include "simulation/prepare_packing.hpp"

namespace soilbin::lab {

struct Specimen {
    PreparedPacking prepared;  // the World at bonding: discs and bonds, no tools
    Box extent_m;              // the discs' outer extent (centres +- radii)
};

// The specimen of a bed prepared in the mould (run_simulation.hpp:
// prepared_bed), taken out of it: the bed was bonded under its weight and
// the mould's walls, so freed it springs out a little. It comes to rest
// without gravity and with the settling's damping to ground
// (packing.settle_damping_per_s, until packing.settle_ke_per_disc_J or
// packing.settle_s), on the named engine, before any platen touches it.
// Unless `release`: the specimen then stays as bonded, and its extent is the
// mould's (walls, floor, the highest disc top), for platens that take the
// mould walls' place.
Specimen specimen_of(const Scenario& scenario, PreparedPacking prepared, std::string_view engine, Progress& progress,
                     bool release);

// A platen: a rigid rectangle that stays where it is until steered (servo.hpp).
ToolSettings platen(std::string name, const Box& box_m, double friction_deg);

// The scenario the loading runs under: the soil's law and time step, no
// gravity (a test machine zeroes the specimen's weight), the platens as its
// tools, and a bin whose walls lie a specimen's size beyond `reach_m`, the
// box that the specimen and the platens stay in.
Scenario loading_frame(const Scenario& scenario, const Box& reach_m, std::vector<ToolSettings> platens);

// The specimen's discs and bonds at rest, and the frame's platens at their start.
World loading_world(const Specimen& specimen, const Scenario& frame);

// Where a flat platen face first touches the discs: the highest disc top
// (or, with `below`, the lowest disc bottom) over the face's span [x_lo, x_hi].
double face_height_m(const Discs& discs, double x_lo_m, double x_hi_m, bool below);

}  // namespace soilbin::lab
