#pragma once
// A validated scenario: everything a run needs, in SI units, read from a TOML
// file under scenarios/ (see docs/scenario-format.md for every key).
//
// Coordinates: x = 0 at the bin centre, y = 0 at the initial soil surface,
// y negative downwards. The bin spans x in [-width/2, +width/2], y >= -depth.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "bonds/normal_joints.hpp"
#include "geometry/vec2.hpp"

namespace soilbin {

struct RunSettings {
    double duration_s = 0.0;          // simulated time after settling
    double dt_s = 0.0;                // time step
    std::uint64_t seed = 1;           // drives every random choice (lattice mix)
    double gravity_m_per_s2 = 9.81;   // acts in -y
    double output_every_s = 1e-3;     // timeseries.csv sampling interval
    double global_damping_per_s = 0;  // viscous damping of the run itself (0: none, as in the paper)
    // Times at which the disc positions and tool offsets are saved for the
    // pictures, increasing, each in [0, duration_s]. Absent in the file: the
    // start, the quarter points of each tool's motion within the run, and the end.
    std::vector<double> snapshots_s;
    // Interval of the frames the viewer plays (frames.bin, docs/viewer.md);
    // 0: no frames.
    double frames_every_s = 0.0;
    // Interval of the VTK frames for ParaView (vtk/, *.pvd; docs/outputs.md); 0: none.
    double vtk_every_s = 0.0;
    // Interval of checkpoint.bin, the run's whole state for `soilbin run
    // --resume` (docs/outputs.md); 0: none.
    double checkpoint_every_s = 0.0;
};

struct BinSettings {
    double width_m = 0.0;
    double depth_m = 0.0;
    double wall_friction_deg = 0.0;  // disc-wall friction; walls carry no cohesion
};

enum class PackingKind { grown, lattice, rows, file };

struct PackingSettings {
    PackingKind kind = PackingKind::lattice;
    std::vector<double> diameters_m;     // one entry per element type
    std::vector<double> masses_kg;       // same length as diameters_m
    std::vector<double> fractions;       // grown, lattice, rows: number fraction of each type, sums to 1
    std::filesystem::path file;          // file: CSV of x_m, y_m, r_m (absolute after loading)
    double spacing_m = 0.0;              // lattice: centre spacing in a row (0: the largest diameter)
    double fill_height_m = 0.0;          // grown, lattice, rows: height filled above the floor before settling
    double solid_fraction = 0.84;        // grown: area share the discs would cover in the fill at full size
    double grow_start_ratio = 0.7;       // grown: radii at the random start, as a share of the full radii
    double grow_s = 0.1;                 // grown: simulated time over which the radii grow to full size
    double settle_s = 0.0;               // longest settling time (0: no settling)
    double settle_ke_per_disc_J = 1e-8;  // settling ends once the mean kinetic energy falls below
    double settle_damping_per_s = 10.0;  // viscous damping during settling only
    double settle_friction_deg = 0.0;    // friction between discs and with the walls while settling
};

enum class DampingScheme {
    implicit_per_disc,  // default: each disc's own dashpot terms are implicit (docs/numerics.md)
    explicit_paper,     // the literal explicit update; refused above its own stability bound
};

struct ContactSettings {
    double kn_N_per_m = 0.0;    // k_np: normal spring in compression (eq. 2)
    double kt_N_per_m = 0.0;    // k_t: normal spring in tension (eq. 3)
    double ks_N_per_m = 0.0;    // k_sp: tangential spring (eq. 4)
    double friction_deg = 0.0;  // phi (eqs. 5, 9, 10)
    double cohesion_N = 0.0;    // C (eqs. 5, 6)
    double dc = 0.0;            // d_c: coefficient for tensile failure (eq. 1), in (0, 1)
    // Dashpots; a negative value means "derive it as sqrt(2 m_2 k)" (section 2.5).
    double eta_n_Ns_per_m = -1.0;
    double eta_t_Ns_per_m = -1.0;
    double eta_s_Ns_per_m = -1.0;
    DampingScheme damping = DampingScheme::implicit_per_disc;
    bonds::NormalJoints joints = bonds::NormalJoints::fig5;  // Fig. 5's one-way joints, or eqs. 2 and 3 as written
};

// One convex piece of a tool, vertices counter-clockwise, in metres, at the
// tool's nominal position (motion offset zero).
struct ConvexPiece {
    std::vector<Vec2> vertices_m;
};

enum class MotionKind { fixed, sine, linear };

struct MotionSettings {
    MotionKind kind = MotionKind::fixed;
    double amplitude_m = 0.0;   // sine: displacement -A cos(2 pi f (t - t0))
    double frequency_Hz = 0.0;  // sine
    double start_s = 0.0;       // t0
    double duration_s = 0.0;    // T: the motion acts during [t0, t0 + T]
    Vec2 velocity_m_per_s{};    // linear: constant velocity during [t0, t0 + T]
    // linear: the offset at t0. Scenario files have none (0); a lab test's
    // servo steers a platen by starting a new leg where the platen stands.
    Vec2 from_m{};
};

struct ToolSettings {
    std::string name;
    std::vector<ConvexPiece> pieces;  // polygons and arcs, already split into convex pieces
    MotionSettings motion;
    double friction_deg = 0.0;  // disc-tool friction; tools carry no cohesion
};

// Settings of the Box2D hybrid engine only (docs/box2d-engine.md).
struct Box2dSettings {
    double units_per_m = 1000.0;  // Box2D length units per metre (1000: millimetres)
};

// How closely `soilbin compare` expects the two engines to agree
// (docs/box2d-engine.md explains each default).
struct CompareTolerances {
    double bonds_broken_rel = 0.25;    // each mode's count: relative to the reference...
    double bonds_broken_abs = 10.0;    // ...or this many bonds, whichever is larger
    double first_failure_s = 0.002;    // s
    double peak_force_rel = 0.05;      // each tool
    double work_rel = 0.20;            // each tool
    double kinetic_energy_rel = 0.20;  // RMS difference of the histories over the reference's RMS
    double positions_rms_m = 0.004;    // RMS distance between the final positions of each disc
    double broken_map_overlap = 0.60;  // least weighted overlap of the two maps of broken bonds
    double map_cell_m = 0.04;          // cell size of those maps
};

enum class LabKind { none, bending, biaxial, tension };

// A laboratory test on a specimen of the scenario's own soil (src/lab/,
// docs/calibration.md). The specimen is packed, settled and bonded in a mould
// of its size, as a bin of that size (Scenario::bin), then taken out and
// loaded between rigid platens with gravity off, as a test machine zeroes
// the specimen's weight.
struct LabSettings {
    LabKind kind = LabKind::none;
    double specimen_width_m = 0.0;  // the mould's inside: the specimen's size before loading
    double specimen_height_m = 0.0;
    double element_thickness_m = 0.15;  // a: the discs' length out of the plane (section 2.5), for stresses
    // bending: three-point, supports under the beam span_m apart, a loader on its middle.
    double span_m = 0.0;
    double loading_velocity_m_per_s = 0.0;  // the loader's speed
    double max_deflection_m = 0.0;          // where loading stops
    double prism_thickness_m = 0.05;        // the measured prism across the section (section 2.5: 5 cm)
    // biaxial: each confinement held by servo-controlled side walls while the top platen comes down.
    std::vector<double> confining_pressures_Pa;
    // biaxial and tension: the axial strain rate and the axial strain where loading stops.
    double strain_rate_per_s = 0.0;
    double max_strain = 0.0;
};

struct Scenario {
    std::string name;  // results go to results/<name>/ by default
    std::string description;
    std::filesystem::path source_file;  // the TOML file it came from
    RunSettings run;
    BinSettings bin;
    PackingSettings packing;
    ContactSettings contact;
    std::vector<ToolSettings> tools;
    Box2dSettings box2d;
    CompareTolerances compare;
    LabSettings lab;  // kind none: a soil-bin run
};

}  // namespace soilbin
