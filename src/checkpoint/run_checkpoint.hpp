#pragma once
// checkpoint.bin (run.checkpoint_every_s): a run's whole state after one of
// its steps, written whole (atomic_file.hpp), so that a run killed at any
// point leaves the last complete one, and `soilbin run --resume` goes on from
// it to the same bytes an uninterrupted run writes (docs/outputs.md).
//
// The file: 8 bytes "SOILCKPT" and the format's version (uint32); then, in
// byte_archive.hpp's layout, the scenario as run (its resolved TOML) and the
// engine's name, read first so that another scenario's checkpoint is refused
// before anything else; then the steps done, the packing report (JSON), the
// World at t = 0 (the bonded bed, which displacements, the fabric and the
// energy bound are measured from) and the World now (discs, bonds with their
// state and springs, each tool's pose and what it felt, the clock), the
// engine's contact springs, and the recorders' state; last, a checksum of all
// before it (fnv1a64), so that a damaged file is refused before it is read.
// No neighbour list is saved: the kernel's bits do not depend on when its
// lists are rebuilt, so the resumed engine builds its own.
#include <cstdint>
#include <filesystem>
#include <string>

#include "engines/common/contact_history.hpp"
#include "scenario/scenario.hpp"
#include "simulation/prepare_packing.hpp"
#include "state/world.hpp"

namespace soilbin {

// Raised whenever what the file holds changes; an older file is refused.
constexpr std::uint32_t kCheckpointFormat = 1;

struct CheckpointHeader {
    std::uint32_t format = kCheckpointFormat;
    std::string scenario_toml;  // resolved, as run
    std::string engine;
};

struct RunCheckpoint {
    CheckpointHeader header;
    std::int64_t steps_done = 0;  // of the run's steps
    PackingReport packing;
    double settle_wall_time_s = 0.0;
    World start, now;
    ContactHistory contacts;
    std::string recorders;  // the recorders' own bytes
};

// What a resumed run must match: the scenario as run, less its first line
// (a comment naming the command that resolved it), hashed (text_hash.hpp).
std::string scenario_fingerprint(const std::string& resolved_toml);

void write_checkpoint(const std::filesystem::path& file, const RunCheckpoint& checkpoint);

// The scenario and engine a checkpoint was written by. Throws
// std::invalid_argument, naming the file, where it is missing, is not a
// checkpoint, or is of another format.
CheckpointHeader read_checkpoint_header(const std::filesystem::path& file);

// The whole checkpoint; the tools are made from `scenario` (which must be
// the checkpoint's) and given their saved state.
RunCheckpoint read_checkpoint(const std::filesystem::path& file, const Scenario& scenario);

}  // namespace soilbin
