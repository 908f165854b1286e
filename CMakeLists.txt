cmake_minimum_required(VERSION 3.22)
project(soilbin VERSION 0.1.0 LANGUAGES CXX)

# soilbin: a 2D bonded-disc DEM of a vibrating subsoiler cracking cohesive soil.
# Layout: bonds/ (the shared contact and bond law), src/ (scenario, packing,
# engines, simulation, observers, pictures, sweep, cli), tests/ (mirrors src/ and bonds/).

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SOILBIN_TESTS "Build the Catch2 test suite" ON)
# The stepping kernels are built for the machine that builds them (make run
# and make test build where they run). Results do not change with it: FMA
# contraction stays off below, and nothing is reassociated.
option(SOILBIN_NATIVE "Optimise the kernels for the building machine's CPU (-march=native)" ON)
# Another CPU to build the kernels for (as -march takes it, e.g. skylake-avx512),
# with SOILBIN_NATIVE on: to compile a vector path this machine cannot run.
set(SOILBIN_KERNEL_ARCH "native" CACHE STRING "the -march of the kernels' files when SOILBIN_NATIVE is on")
option(SOILBIN_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
# libFuzzer targets for the scenario loader and the packing reader (clang
# only; docs/reliability.md): every file built for fuzzing, with the sanitizers.
option(SOILBIN_FUZZ "Build the libFuzzer targets (needs clang: CXX=clang++-14)" OFF)

find_package(box2d 2.4 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
# soilbin calibrate's derivative-free optimizers (Debian's libnlopt-cxx-dev); its
# nlopt.hpp is inline over the C library, NLopt::nlopt.
find_package(NLopt 2.7 REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)

# Reproducible floating point: no fused multiply-add contraction, so that a
# run gives the same bits whatever the compiler decides to fuse.
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off)
if(SOILBIN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(SOILBIN_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

add_library(soilbin_core STATIC
  bonds/bond_table.cpp
  src/scenario/derived.cpp
  src/scenario/load_scenario.cpp
  src/scenario/toml_reader.cpp
  src/scenario/overrides.cpp
  src/geometry/convex_polygon.cpp
  src/geometry/arc_pieces.cpp
  src/motion/motion.cpp
  src/packing/element_types.cpp
  src/packing/grown_packing.cpp
  src/packing/lattice_packing.cpp
  src/packing/file_packing.cpp
  src/packing/rows_packing.cpp
  src/packing/strip_order.cpp
  src/state/world.cpp
  src/engines/reference/neighbour_list.cpp
  src/engines/reference/pair_block.cpp
  src/engines/reference/pair_incidence.cpp
  src/engines/reference/pair_sums.cpp
  src/engines/reference/disc_records.cpp
  src/engines/reference/thread_split.cpp
  src/engines/reference/rigid_neighbours.cpp
  src/geometry/rigid_surfaces.cpp
  src/engines/reference/reference_engine.cpp
  src/engines/plain/plain_engine.cpp
  src/engines/make_engine.cpp
  src/engines/box2d/box2d_engine.cpp
  src/engines/box2d/broadphase_pairs.cpp
  src/engines/box2d/disc_pair_list.cpp
  src/engines/common/disc_loads.cpp
  src/engines/common/close_pairs.cpp
  src/simulation/grow_bed.cpp
  src/simulation/prepare_packing.cpp
  src/simulation/shared_bed.cpp
  src/simulation/run_simulation.cpp
  src/simulation/energy_guard.cpp
  src/observers/atomic_file.cpp
  src/observers/summary_json.cpp
  src/observers/timeseries_csv.cpp
  src/observers/final_state_csv.cpp
  src/observers/progress.cpp
  src/compare/metrics.cpp
  src/compare/compare_engines.cpp
  src/compare/compare_ensembles.cpp
  src/compare/ensemble_rule.cpp
  src/compare/student_t.cpp
  src/compare/rebound.cpp
  src/checkpoint/run_checkpoint.cpp
  src/checkpoint/world_bytes.cpp
  src/observers/snapshots.cpp
  src/observers/frames_file.cpp
  src/observers/frames_reader.cpp
  src/observers/vtk_files.cpp
  src/pictures/results_files.cpp
  src/pictures/surface_profile.cpp
  src/pictures/text.cpp
  src/pictures/bin_picture.cpp
  src/pictures/plot.cpp
  src/pictures/run_plots.cpp
  src/pictures/bond_rose.cpp
  src/pictures/png_file.cpp
  src/pictures/image_file.cpp
  src/pictures/saved_run.cpp
  src/pictures/render_results.cpp
  src/pictures/montage.cpp
  src/pictures/zone_outlines.cpp
  src/metrics/metrics_input.cpp
  src/metrics/cell_grid.cpp
  src/metrics/failure_zone.cpp
  src/metrics/plane_angle.cpp
  src/metrics/surface_heave.cpp
  src/metrics/loosening.cpp
  src/metrics/tool_power.cpp
  src/metrics/failure_metrics.cpp
  src/metrics/recompute_metrics.cpp
  src/metrics/metrics_table.cpp
  src/metrics/fabric.cpp
  src/metrics/bed_fabric.cpp
  src/viewer/view_page.cpp
  src/sweep/sweep_plan.cpp
  src/sweep/sweep_stats.cpp
  src/sweep/sweep_tables.cpp
  src/sweep/sweep_pictures.cpp
  src/sweep/point_queue.cpp
  src/sweep/run_sweep.cpp
  src/lab/specimen.cpp
  src/lab/loading_rig.cpp
  src/lab/line_fit.cpp
  src/lab/bending.cpp
  src/lab/biaxial.cpp
  src/lab/tension.cpp
  src/lab/lab_plot.cpp
  src/lab/run_lab.cpp
  src/calibrate/calibration_plan.cpp
  src/calibrate/run_calibration.cpp
  src/calibrate/calibration_outputs.cpp
  src/cli/commands.cpp
)
# libfccp's header trips a GCC 12 warning about its own strncpy.
set_source_files_properties(src/packing/file_packing.cpp src/pictures/results_files.cpp
                            tests/simulation/paper_scenarios_test.cpp tests/teaching/bond_demos_test.cpp
                            tests/teaching/beam_demo_test.cpp tests/teaching/box2d_demos_test.cpp
                            tests/teaching/soil_demos_test.cpp
                            tests/teaching/tutorial_pages_test.cpp
                            PROPERTIES COMPILE_OPTIONS -Wno-stringop-truncation)
# The kernels: sqrt need not set errno (it never sees a negative), so that
# loops over pairs can run several at once; the results are the same bits.
set(SOILBIN_KERNEL_SOURCES src/engines/reference/reference_engine.cpp src/engines/reference/neighbour_list.cpp
    src/engines/reference/pair_block.cpp src/engines/reference/disc_records.cpp
    src/engines/reference/pair_incidence.cpp src/engines/reference/pair_sums.cpp
    src/engines/reference/rigid_neighbours.cpp src/engines/common/disc_loads.cpp)
set_property(SOURCE ${SOILBIN_KERNEL_SOURCES} APPEND PROPERTY COMPILE_OPTIONS -fno-math-errno)
# GCC tunes recent Intel and AMD CPUs to vectorise with 256-bit registers
# even where they have AVX-512; the kernels' loops over pairs and discs ask
# for 512, with the same bits (lane by lane, the same scalar operations;
# docs/reference-kernel.md).
if(SOILBIN_NATIVE)
  set_property(SOURCE ${SOILBIN_KERNEL_SOURCES} APPEND PROPERTY COMPILE_OPTIONS -march=${SOILBIN_KERNEL_ARCH}
               -mprefer-vector-width=512)
endif()
# The kernels' feature switches, one answer for all their files, set here and
# not by whichever header a file happens to include first:
# SOILBIN_GATHER6 (engines/reference/record_rows.hpp) needs AVX-512 F and DQ
# where the kernels are built, and SOILBIN_PAIR_SUMS_AVX512 also VL.
include(CheckCXXSourceCompiles)
set(soilbin_gather6 0)
set(soilbin_pair_sums_avx512 0)
if(SOILBIN_NATIVE)
  set(CMAKE_REQUIRED_FLAGS "-march=${SOILBIN_KERNEL_ARCH}")
  string(MAKE_C_IDENTIFIER "${SOILBIN_KERNEL_ARCH}" soilbin_arch_id)
  check_cxx_source_compiles("#if !defined(__AVX512F__) || !defined(__AVX512DQ__)
#error no AVX-512 F and DQ
#endif
int main() { return 0; }" SOILBIN_KERNELS_HAVE_AVX512DQ_${soilbin_arch_id})
  check_cxx_source_compiles("#if !defined(__AVX512F__) || !defined(__AVX512DQ__) || !defined(__AVX512VL__)
#error no AVX-512 F, DQ and VL
#endif
int main() { return 0; }" SOILBIN_KERNELS_HAVE_AVX512VL_${soilbin_arch_id})
  unset(CMAKE_REQUIRED_FLAGS)
  if(SOILBIN_KERNELS_HAVE_AVX512DQ_${soilbin_arch_id})
    set(soilbin_gather6 1)
  endif()
  if(SOILBIN_KERNELS_HAVE_AVX512VL_${soilbin_arch_id})
    set(soilbin_pair_sums_avx512 1)
  endif()
endif()
set_property(SOURCE ${SOILBIN_KERNEL_SOURCES} APPEND PROPERTY COMPILE_DEFINITIONS
             SOILBIN_GATHER6=${soilbin_gather6} SOILBIN_PAIR_SUMS_AVX512=${soilbin_pair_sums_avx512})
message(STATUS "soilbin kernels: -march=${SOILBIN_KERNEL_ARCH} (SOILBIN_NATIVE=${SOILBIN_NATIVE}), "
               "SOILBIN_GATHER6=${soilbin_gather6}, SOILBIN_PAIR_SUMS_AVX512=${soilbin_pair_sums_avx512}")
# The viewer's page (src/viewer/page/) compiled in as string constants; editing
# a page file re-runs CMake, which regenerates the header.
set(SOILBIN_PAGE_DIR ${PROJECT_SOURCE_DIR}/src/viewer/page)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${SOILBIN_PAGE_DIR}/view.html ${SOILBIN_PAGE_DIR}/view.css ${SOILBIN_PAGE_DIR}/view.js)
file(READ ${SOILBIN_PAGE_DIR}/view.html SOILBIN_PAGE_HTML)
file(READ ${SOILBIN_PAGE_DIR}/view.css SOILBIN_PAGE_CSS)
file(READ ${SOILBIN_PAGE_DIR}/view.js SOILBIN_PAGE_JS)
configure_file(src/viewer/page_template.hpp.in ${PROJECT_BINARY_DIR}/generated/viewer/page_template.hpp @ONLY)
target_include_directories(soilbin_core PUBLIC ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}
                           ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(soilbin_core PUBLIC box2d::box2d tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json
                      CLI11::CLI11 OpenMP::OpenMP_CXX PkgConfig::CAIRO PkgConfig::PNG Eigen3::Eigen
                      NLopt::nlopt)

# `mpirun -n K soilbin sweep` (docs/sweeps.md): with MPI where CMake finds it
# (Debian's libopenmpi-dev, which `make deps` installs); without, the sweep
# runs on one machine and refuses mpirun, saying why.
find_package(MPI COMPONENTS CXX)
if(MPI_CXX_FOUND)
  target_sources(soilbin_core PRIVATE src/sweep/mpi_sweep.cpp)
  target_link_libraries(soilbin_core PUBLIC MPI::MPI_CXX)
  target_compile_definitions(soilbin_core PUBLIC SOILBIN_HAVE_MPI)
  message(STATUS "soilbin sweep: MPI ${MPI_CXX_VERSION} found, mpirun deals the points")
else()
  message(STATUS "soilbin sweep: MPI not found, so no mpirun (install libopenmpi-dev to have it)")
endif()

add_executable(soilbin src/cli/main.cpp)
target_link_libraries(soilbin PRIVATE soilbin_core)

if(SOILBIN_FUZZ)
  foreach(target scenario packing)
    add_executable(soilbin_fuzz_${target} tests/fuzz/${target}_fuzz.cpp)
    target_link_libraries(soilbin_fuzz_${target} PRIVATE soilbin_core)
    target_link_options(soilbin_fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()

# `make bench` (Google Benchmark): built only on request, never by `make test`.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(soilbin_bench EXCLUDE_FROM_ALL tests/benchmarks/engine_bench.cpp)
  target_link_libraries(soilbin_bench PRIVATE soilbin_core benchmark::benchmark)
  target_compile_definitions(soilbin_bench PRIVATE SOILBIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
# A developer's check: soilbin compare --seeds with a torque fault in the hybrid (docs/box2d-engine.md).
add_executable(soilbin_compare_fault EXCLUDE_FROM_ALL tests/tools/compare_with_fault.cpp)
target_link_libraries(soilbin_compare_fault PRIVATE soilbin_core)
# A kernel change's speed and bits side by side (docs/performance.md); built by `make bench`.
add_executable(soilbin_step_hash EXCLUDE_FROM_ALL tests/benchmarks/step_hash.cpp)
target_link_libraries(soilbin_step_hash PRIVATE soilbin_core)
# The disc-floor restitution against dt (docs/convergence.md); built by `make bench`.
add_executable(soilbin_restitution EXCLUDE_FROM_ALL tests/benchmarks/restitution.cpp)
target_include_directories(soilbin_restitution PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(soilbin_restitution PRIVATE soilbin_core)

if(SOILBIN_TESTS)
  enable_testing()
  find_package(Catch2 2 REQUIRED)
  include(Catch)
  add_executable(soilbin_tests
    tests/main.cpp
    tests/bonds/contact_law_test.cpp
    tests/bonds/implicit_damping_test.cpp
    tests/scenario/load_scenario_test.cpp
    tests/scenario/derived_test.cpp
    tests/geometry/convex_polygon_test.cpp
    tests/motion/motion_test.cpp
    tests/packing/packing_test.cpp
    tests/packing/grown_packing_test.cpp
    tests/packing/strip_order_test.cpp
    tests/engines/reference/neighbour_list_test.cpp
    tests/engines/micro_cases_test.cpp
    tests/engines/common/disc_loads_test.cpp
    tests/engines/reference/rest_stability_test.cpp
    tests/engines/reference/kernel_order_test.cpp
    tests/engines/reference/select_law_test.cpp
    tests/engines/reference/thread_split_test.cpp
    tests/engines/reference/disc_records_test.cpp
    tests/engines/reference/pair_incidence_test.cpp
    tests/engines/reference/rigid_neighbours_test.cpp
    tests/engines/reference/mirror_symmetry_test.cpp
    tests/engines/plain/plain_engine_test.cpp
    tests/engines/box2d/box2d_engine_test.cpp
    tests/engines/box2d/disc_pair_list_test.cpp
    tests/engines/plain/same_bits_test.cpp
    tests/simulation/paper_scenarios_test.cpp
    tests/simulation/float_cases_test.cpp
    tests/cli/cli_test.cpp
    tests/cli/metrics_command_test.cpp
    tests/compare/compare_engines_test.cpp
    tests/compare/compare_ensembles_test.cpp
    tests/compare/ensemble_rule_test.cpp
    tests/compare/rebound_test.cpp
    tests/pictures/pixel_map_test.cpp
    tests/pictures/plot_test.cpp
    tests/pictures/surface_profile_test.cpp
    tests/pictures/render_test.cpp
    tests/pictures/png_file_test.cpp
    tests/pictures/overlays_test.cpp
    tests/pictures/bond_rose_test.cpp
    tests/metrics/failure_zone_test.cpp
    tests/metrics/plane_angle_test.cpp
    tests/metrics/outer_plane_test.cpp
    tests/metrics/surface_heave_test.cpp
    tests/metrics/loosening_test.cpp
    tests/metrics/undisturbed_test.cpp
    tests/metrics/tool_power_test.cpp
    tests/metrics/metrics_input_test.cpp
    tests/metrics/metrics_table_test.cpp
    tests/metrics/fabric_test.cpp
    tests/teaching/bond_demos_test.cpp
    tests/teaching/beam_demo_test.cpp
    tests/teaching/box2d_demos_test.cpp
    tests/teaching/soil_demos_test.cpp
    tests/teaching/tutorial_pages_test.cpp
    tests/observers/frames_file_test.cpp
    tests/viewer/view_page_test.cpp
    tests/docs/cited_paths_test.cpp
    tests/simulation/shared_bed_test.cpp
    tests/simulation/prepare_on_engines_test.cpp
    tests/sweep/sweep_plan_test.cpp
    tests/sweep/sweep_stats_test.cpp
    tests/lab/line_fit_test.cpp
    tests/lab/bending_test.cpp
    tests/lab/tension_test.cpp
    tests/lab/biaxial_test.cpp
    tests/calibrate/calibration_plan_test.cpp
    tests/cli/bad_input_test.cpp
    tests/observers/vtk_files_test.cpp
    tests/simulation/energy_guard_test.cpp
    tests/teaching/calibration_demo_test.cpp
    tests/sweep/sweep_command_test.cpp
    tests/checkpoint/run_checkpoint_test.cpp
  )
  if(MPI_CXX_FOUND)
    target_sources(soilbin_tests PRIVATE tests/sweep/sweep_mpi_test.cpp)
  endif()
  target_include_directories(soilbin_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(soilbin_tests PRIVATE soilbin_core Catch2::Catch2)
  target_compile_definitions(soilbin_tests PRIVATE
    SOILBIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SOILBIN_BINARY="$<TARGET_FILE:soilbin>")
  add_dependencies(soilbin_tests soilbin)
  # ctest -j runs tests side by side, each with its OpenMP team: threads that
  # spin while they wait would take the cores from the other test's threads.
  catch_discover_tests(soilbin_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                       PROPERTIES ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE")
  # The layout of .clang-format, where clang-format 14 is installed (make deps installs it;
  # other versions lay some lines out otherwise).
  find_program(SOILBIN_CLANG_FORMAT NAMES clang-format-14)
  if(SOILBIN_CLANG_FORMAT)
    add_test(NAME every_cpp_file_follows_clang_format
             COMMAND ${PROJECT_SOURCE_DIR}/tests/format_check.sh ${SOILBIN_CLANG_FORMAT} ${PROJECT_SOURCE_DIR})
  else()
    message(STATUS "soilbin tests: clang-format-14 not found, so the layout is not checked (install clang-format-14)")
  endif()

  # The viewer in a real headless Chromium (tests/viewer/, docs/viewer.md).
  # Registered whether or not node, chromium and playwright-core are present,
  # so that a machine without them fails it loudly instead of skipping it;
  # `make test` installs all three.
  find_program(SOILBIN_NODE node)
  if(SOILBIN_NODE)
    add_test(NAME viewer_in_chromium
             COMMAND ${SOILBIN_NODE} ${PROJECT_SOURCE_DIR}/tests/viewer/view_in_chromium.mjs $<TARGET_FILE:soilbin>
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  else()
    add_test(NAME viewer_in_chromium
             COMMAND sh -c "echo 'viewer_in_chromium: node not found; make test installs nodejs, npm and chromium' >&2; exit 1")
  endif()
  set_tests_properties(viewer_in_chromium PROPERTIES TIMEOUT 300 LABELS "viewer;slow")
endif()
