configure_file(lsgrain/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/lsgrain/version.h @ONLY)

# Sources that instantiate OpenVDB templates are few and kept apart: they dominate build time.
add_library(lsgrain
  lsgrain/error.cpp
  lsgrain/mesh/mesh.cpp
  lsgrain/mesh/units.cpp
  lsgrain/mesh/clean_mesh.cpp
  lsgrain/mesh/load_mesh.cpp
  lsgrain/mesh/read_ply.cpp
  lsgrain/mesh/read_off.cpp
  lsgrain/mesh/save_mesh.cpp
  lsgrain/io/atomic_file.cpp
  lsgrain/io/staging_folder.cpp
  lsgrain/io/shape_table.cpp
  lsgrain/io/shape_json.cpp
  lsgrain/io/vdb_file.cpp
  lsgrain/io/check_vdb_file.cpp
  lsgrain/levelset/from_mesh.cpp
  lsgrain/levelset/to_mesh.cpp
  lsgrain/levelset/mass_properties.cpp
  lsgrain/levelset/grid_mass.cpp
  lsgrain/levelset/diagnostics.cpp
  lsgrain/levelset/check_level_set.cpp
  lsgrain/levelset/voxel_size.cpp
  lsgrain/shape/surface_measures.cpp
  lsgrain/shape/shape_indices.cpp
  lsgrain/shape/measure.cpp
  lsgrain/shape/measure_level_set.cpp
  lsgrain/particle_options.cpp
  lsgrain/particle.cpp
  lsgrain/generate/ballast_generator.cpp
  lsgrain/abrasion/firey_flow.cpp
  lsgrain/abrasion/leaf_blocks.cpp
  lsgrain/abrasion/band_redistance.cpp
  lsgrain/abrasion/abrade_levels.cpp
  lsgrain/abrasion/write_abrasion.cpp
  lsgrain/abrasion/abrade_files.cpp
  lsgrain/io/abrasion_table.cpp
  lsgrain/io/text_file.cpp
  lsgrain/io/csv_columns.cpp
  lsgrain/io/ply_scalars.cpp
  lsgrain/asperity/point_grid.cpp
  lsgrain/asperity/apss_curvature.cpp
  lsgrain/study/shape_study.cpp
  lsgrain/study/study_outputs.cpp
  lsgrain/study/study_files.cpp
  lsgrain/for_each_input.cpp
  lsgrain/progress.cpp
  lsgrain/shape/measure_files.cpp
  lsgrain/study/grading.cpp
  lsgrain/study/triaxial_study_config.cpp
  lsgrain/study/triaxial_study.cpp
  lsgrain/study/level_table.cpp
  lsgrain/dem/shape.cpp
  lsgrain/dem/rigid_body.cpp
  lsgrain/dem/broad_phase.cpp
  lsgrain/dem/periodic_cell.cpp
  lsgrain/dem/periodic_broad_phase.cpp
  lsgrain/dem/cell_servo.cpp
  lsgrain/dem/contact_geometry.cpp
  lsgrain/dem/contact_law.cpp
  lsgrain/dem/pair_contact.cpp
  lsgrain/dem/simulation.cpp
  lsgrain/dem/body_states.cpp
  lsgrain/dem/vtk_snapshots.cpp
  lsgrain/dem/core_solid_fraction.cpp
  lsgrain/dem/love_weber.cpp
  lsgrain/dem/servo_wall.cpp
  lsgrain/dem/specimen.cpp
  lsgrain/dem/simulation_state.cpp
  lsgrain/dem/simulation_bodies.cpp
  lsgrain/triaxial/triaxial_config.cpp
  lsgrain/dem/shape_library.cpp
  lsgrain/triaxial/triaxial_run.cpp
  lsgrain/triaxial/triaxial_recorder.cpp
  lsgrain/triaxial/triaxial_run_state.cpp
  lsgrain/triaxial/triaxial_result.cpp
  lsgrain/triaxial/effective_config.cpp
  lsgrain/triaxial/output_ledger.cpp
  lsgrain/triaxial/checkpoint_guard.cpp lsgrain/triaxial/run_estimate.cpp lsgrain/triaxial/triaxial_specimen.cpp
  lsgrain/io/vtp_file.cpp
  lsgrain/io/vtp_surface.cpp
  lsgrain/generate/superellipsoid.cpp
  lsgrain/micro/contact_snapshot.cpp
  lsgrain/micro/subnetworks.cpp
  lsgrain/micro/friction_mobilization.cpp
  lsgrain/micro/fabric.cpp
  lsgrain/micro/micro_measures.cpp
  lsgrain/micro/analyze_run.cpp
  lsgrain/micro/force_chains.cpp
  lsgrain/bench/process_memory.cpp
  lsgrain/bench/dense_mass.cpp
  lsgrain/bench/shape_bench.cpp
  lsgrain/bench/abrasion_bench.cpp
  lsgrain/bench/asperity_bench.cpp
  lsgrain/bench/wall_compression.cpp
  lsgrain/bench/boundary_cost.cpp
  lsgrain/bench/breakage_cost.cpp
  lsgrain/bench/clump_bench.cpp
  lsgrain/io/input_file.cpp
  lsgrain/levelset/widen_band.cpp
  lsgrain/clumps/interior_distance.cpp
  lsgrain/clumps/sphere_candidates.cpp
  lsgrain/clumps/clump_coverage.cpp
  lsgrain/clumps/sphere_clump.cpp
  lsgrain/clumps/clump_level_set.cpp
  lsgrain/clumps/clump_fidelity.cpp
  lsgrain/clumps/clump_frame.cpp
  lsgrain/clumps/clump_formats.cpp
  lsgrain/clumps/export_clumps.cpp
  lsgrain/breakage/split_level_set.cpp
  lsgrain/breakage/fragment_body.cpp
  lsgrain/breakage/breakage_criterion.cpp
  lsgrain/breakage/grain_stress.cpp
  lsgrain/breakage/weibull_fit.cpp
  lsgrain/breakage/crush_test.cpp
  lsgrain/breakage/crush_series.cpp
  lsgrain/breakage/grain_breakage.cpp
  lsgrain/breakage/breakage_indices.cpp
  lsgrain/progress_printer.cpp
  lsgrain/study/seed_statistics.cpp
  lsgrain/triaxial/shape_set.cpp
  lsgrain/study/study_estimate.cpp
)
# The clump stage compiles file by file (changes to one do not rebuild a unity batch), and the
# light files added after it.
set_source_files_properties(
  lsgrain/clumps/interior_distance.cpp lsgrain/clumps/sphere_candidates.cpp lsgrain/clumps/clump_coverage.cpp
  lsgrain/clumps/sphere_clump.cpp lsgrain/clumps/clump_level_set.cpp lsgrain/clumps/clump_fidelity.cpp
  lsgrain/clumps/clump_frame.cpp lsgrain/clumps/clump_formats.cpp lsgrain/clumps/export_clumps.cpp
  lsgrain/breakage/split_level_set.cpp lsgrain/breakage/fragment_body.cpp lsgrain/breakage/breakage_criterion.cpp
  lsgrain/breakage/grain_stress.cpp lsgrain/breakage/weibull_fit.cpp lsgrain/breakage/crush_test.cpp lsgrain/breakage/crush_series.cpp
  lsgrain/breakage/grain_breakage.cpp lsgrain/breakage/breakage_indices.cpp lsgrain/study/seed_statistics.cpp
  lsgrain/triaxial/shape_set.cpp lsgrain/study/study_estimate.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
add_library(lsgrain::lsgrain ALIAS lsgrain)
target_include_directories(lsgrain PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(lsgrain PUBLIC OpenVDB::openvdb TBB::tbb Eigen3::Eigen PRIVATE assimp::assimp)
target_compile_options(lsgrain PRIVATE -Wall -Wextra)
# Our copies of OpenVDB's template symbols stay private to the library (lsgrain.map says why).
target_link_options(lsgrain PRIVATE "-Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/lsgrain.map")
set_target_properties(lsgrain PROPERTIES LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lsgrain.map)
# The flow's speed kernel (abrasion/flow_speed.h) vectorises only without errno and FP-trap
# semantics; neither changes a computed value.
set_source_files_properties(lsgrain/abrasion/firey_flow.cpp lsgrain/abrasion/band_redistance.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")
# nlohmann-json is header-only (Debian: nlohmann-json3-dev), used privately.
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(lsgrain PRIVATE nlohmann_json::nlohmann_json)
# toml++ (Debian: libtomlplusplus-dev, a compiled library found by pkg-config) reads triaxial configs.
# zlib (Debian: zlib1g-dev) compresses the bodies' .vtp snapshots as VTK's vtkZLibDataCompressor.
find_package(ZLIB REQUIRED)
target_link_libraries(lsgrain PRIVATE ZLIB::ZLIB)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
target_link_libraries(lsgrain PRIVATE PkgConfig::TOMLPP)

install(TARGETS lsgrain EXPORT lsgrainTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# Internal headers: io/shape_json.h (it includes nlohmann-json, linked privately) and
# triaxial/triaxial_run_impl.h (TriaxialRun's internals).
install(DIRECTORY lsgrain DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h"
        PATTERN "shape_json.h" EXCLUDE PATTERN "triaxial_run_impl.h" EXCLUDE)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/lsgrain/version.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/lsgrain)

# The LIGGGHTS styles: pair lsgrain, fix lsgrain/nve, the contact-history fix, built
# where Debian's libliggghts-dev and OpenMPI are installed (scripts/setup.sh installs them).
# LIGGGHTS's headers are flat (error.h, memory.h, version.h, ...): -iquote keeps them away from
# <...> includes. Never define SUPERQUADRIC_ACTIVE_FLAG: Debian built without it (class layouts).
if(LSGRAIN_WITH_LIGGGHTS)
  find_path(LSGRAIN_LIGGGHTS_INCLUDE lammps.h PATHS /usr/include/liggghts NO_DEFAULT_PATH)
  find_library(LSGRAIN_LIGGGHTS_LIBRARY liggghts)
  find_package(MPI COMPONENTS CXX QUIET)
endif()
if(LSGRAIN_WITH_LIGGGHTS AND LSGRAIN_LIGGGHTS_INCLUDE AND LSGRAIN_LIGGGHTS_LIBRARY AND MPI_CXX_FOUND)
  set(LSGRAIN_HAVE_LIGGGHTS ON CACHE INTERNAL "")
  add_library(lsgrain_liggghts
    lsgrain/liggghts/collective.cpp
    lsgrain/liggghts/pair_lsgrain.cpp
    lsgrain/liggghts/pair_settings.cpp
    lsgrain/liggghts/fix_lsgrain_nve.cpp
    lsgrain/liggghts/fix_lsgrain_walls.cpp
    lsgrain/liggghts/fix_lsgrain_cell.cpp
    lsgrain/liggghts/styles.cpp
    lsgrain/liggghts/liggghts_engine.cpp
    lsgrain/liggghts/liggghts_engine_options.cpp
    lsgrain/liggghts/liggghts_engine_state.cpp)
  add_library(lsgrain::liggghts ALIAS lsgrain_liggghts)
  target_link_libraries(lsgrain_liggghts PUBLIC lsgrain MPI::MPI_CXX ${LSGRAIN_LIGGGHTS_LIBRARY})
  target_compile_options(lsgrain_liggghts PRIVATE -Wall -Wextra -Wno-unused-parameter -iquote ${LSGRAIN_LIGGGHTS_INCLUDE})
  set_target_properties(lsgrain_liggghts PROPERTIES INSTALL_RPATH "\$ORIGIN")  # liblsgrain beside it
  install(TARGETS lsgrain_liggghts LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})  # not in the export: it needs MPI
  message(STATUS "lsgrain: LIGGGHTS found (${LSGRAIN_LIGGGHTS_LIBRARY}): building lsgrain_liggghts and lsgrain-liggghts")
else()
  set(LSGRAIN_HAVE_LIGGGHTS OFF CACHE INTERNAL "")
  message(STATUS "lsgrain: LIGGGHTS or MPI not found: no lsgrain-liggghts (scripts/setup.sh installs liggghts libliggghts-dev)")
endif()
