# File by file: each test file keeps its own helpers (scratch folders, meshes) in an anonymous namespace.
set(CMAKE_UNITY_BUILD OFF)
find_package(Catch2 2 REQUIRED)
include(Catch)

add_executable(lsgrain_tests
  test_main.cpp
  support.cpp
  test_clean_mesh.cpp
  test_mesh_io.cpp
  test_read_ply.cpp
  test_read_off.cpp
  test_mass_properties.cpp
  test_shape_indices.cpp
  test_scans.cpp
  test_generator.cpp
  test_abrasion.cpp
  test_abrasion_scans.cpp
  test_redistance.cpp
  test_apss.cpp
  test_study.cpp
  test_dem_shape.cpp
  test_dem_rigid_body.cpp
  test_dem_broad_phase.cpp
  test_dem_node_lists.cpp
  test_dem_contact.cpp
  test_dem_simulation.cpp
  test_dem_vtk.cpp
  test_dem_boundary.cpp
  test_dem_periodic.cpp
  test_triaxial.cpp
  test_triaxial_shapes.cpp
  test_triaxial_errors.cpp
  test_triaxial_keys.cpp
  test_shape_set.cpp
  test_triaxial_outputs.cpp
  test_triaxial_periodic.cpp
  test_micro.cpp
  test_fuzz_regressions.cpp
  test_reliability.cpp
  test_check_vdb_file.cpp
  test_triaxial_study.cpp
  test_input_checks.cpp
  test_clumps.cpp
  test_clump_coverage.cpp
  test_breakage_split.cpp
  test_breakage_crush.cpp
  test_breakage_engine.cpp
  test_progress_printer.cpp
  dem_support.cpp
  test_write_failures.cpp
)
find_package(ZLIB REQUIRED)  # the test's own reader of compressed .vtp (test_dem_vtk.cpp)
target_link_libraries(lsgrain_tests PRIVATE lsgrain::lsgrain Catch2::Catch2 ZLIB::ZLIB)
target_compile_definitions(lsgrain_tests PRIVATE
  LSGRAIN_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
  LSGRAIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Fast tests run by default; [long] ones carry the ctest label "long" (ctest -L long).
# Scratch files under this build's own temp folder (TMPDIR): two builds' suites (Release and the
# sanitizer build) can run at once without sharing /tmp/lsgrain-test-* folders.
set(LSGRAIN_TEST_TMP ${CMAKE_CURRENT_BINARY_DIR}/tmp)
file(MAKE_DIRECTORY ${LSGRAIN_TEST_TMP})
catch_discover_tests(lsgrain_tests TEST_SPEC "~[long]" PROPERTIES LABELS unit ENVIRONMENT "TMPDIR=${LSGRAIN_TEST_TMP}")
catch_discover_tests(lsgrain_tests TEST_SPEC "[long]" TEST_PREFIX "long:" PROPERTIES LABELS long ENVIRONMENT "TMPDIR=${LSGRAIN_TEST_TMP}")

# End-to-end CLI checks: errors, atomic outputs, and that other readers open our VDB files.
if(TARGET lsgrain_cli)  # not in the sanitizer build (scripts/sanitize.sh)
add_test(NAME cli.errors COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/errors.sh $<TARGET_FILE:lsgrain_cli>
         ${CMAKE_CURRENT_BINARY_DIR}/cli_errors)
add_test(NAME cli.vdb_readers COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/vdb_readers.sh $<TARGET_FILE:lsgrain_cli>
         ${CMAKE_CURRENT_BINARY_DIR}/cli_vdb)
add_test(NAME cli.meshlab_apss COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/meshlab_apss.sh $<TARGET_FILE:lsgrain_cli>
         ${PROJECT_SOURCE_DIR})
add_test(NAME cli.study COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/study.sh $<TARGET_FILE:lsgrain_cli>
         ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli_study)
add_test(NAME cli.study_triaxial_plots COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/study_triaxial_plots.sh
         $<TARGET_FILE:lsgrain_cli> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli_study_triaxial_plots)
set_tests_properties(cli.errors cli.vdb_readers cli.meshlab_apss cli.study cli.study_triaxial_plots PROPERTIES LABELS cli SKIP_RETURN_CODE 77)
add_test(NAME cli.make_shape_set COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/make_shape_set.sh $<TARGET_FILE:lsgrain_cli>
         ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli_make_shape_set)
set_tests_properties(cli.make_shape_set PROPERTIES LABELS cli SKIP_RETURN_CODE 77)
add_test(NAME cli.errors_triaxial COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/errors_triaxial.sh $<TARGET_FILE:lsgrain_cli> ${CMAKE_CURRENT_BINARY_DIR}/cli_errors_triaxial)
set_tests_properties(cli.errors_triaxial PROPERTIES LABELS cli SKIP_RETURN_CODE 77)
add_test(NAME cli.triaxial_periodic COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/triaxial_periodic.sh $<TARGET_FILE:lsgrain_cli>
         ${CMAKE_CURRENT_BINARY_DIR}/cli_triaxial_periodic $<$<TARGET_EXISTS:lsgrain_liggghts_driver>:$<TARGET_FILE:lsgrain_liggghts_driver>>)
set_tests_properties(cli.triaxial_periodic PROPERTIES LABELS cli TIMEOUT 900)
# lsgrain export clumps: errors and determinism; LIGGGHTS and YADE open the clumps (skipped where absent).
foreach(mode errors liggghts yade)
  add_test(NAME cli.export_clumps_${mode} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/export_clumps.sh ${mode} $<TARGET_FILE:lsgrain_cli>
           ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli_export_clumps_${mode})
  set_tests_properties(cli.export_clumps_${mode} PROPERTIES LABELS cli SKIP_RETURN_CODE 77
                       ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
endforeach()
# lsgrain crush: errors, a small series, -j1 = -j2, its figure.
add_test(NAME cli.crush COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/crush.sh $<TARGET_FILE:lsgrain_cli> ${PROJECT_SOURCE_DIR}
         ${CMAKE_CURRENT_BINARY_DIR}/cli_crush)
set_tests_properties(cli.crush PROPERTIES LABELS cli)
# scripts/plot_grading.py: a breakage run's grading.csv drawn; its errors.
add_test(NAME cli.plot_grading COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/plot_grading.sh ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli_plot_grading)
set_tests_properties(cli.plot_grading PROPERTIES LABELS cli SKIP_RETURN_CODE 77)
# A full disk (a small tmpfs: root, or unshare -rm; skipped where neither works): every writer of
# the CLI and the Python module fails with one line, and leaves no partial file and the old one.
if(TARGET lsgrain_python)
  set(LSGRAIN_DISK_FULL_PYTHON ${LSGRAIN_PYTHON_EXECUTABLE} $<TARGET_FILE_DIR:lsgrain_python>)
else()
  set(LSGRAIN_DISK_FULL_PYTHON - -)
endif()
add_test(NAME cli.disk_full COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/disk_full.sh $<TARGET_FILE:lsgrain_cli>
         ${LSGRAIN_DISK_FULL_PYTHON} ${CMAKE_CURRENT_BINARY_DIR}/cli_disk_full)
set_tests_properties(cli.disk_full PROPERTIES LABELS cli SKIP_RETURN_CODE 77 TIMEOUT 300)
# Progress lines in a batch job's log (stderr a file, --progress-every 1).
add_test(NAME cli.progress_log COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/progress_log.sh $<TARGET_FILE:lsgrain_cli> ${CMAKE_CURRENT_BINARY_DIR}/cli_progress_log)
set_tests_properties(cli.progress_log PROPERTIES LABELS cli)
# A run's ParaView state (scripts/paraview_state.py) loaded and rendered by pvpython; skipped without ParaView.
add_test(NAME cli.paraview_state COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/paraview_state.sh $<TARGET_FILE:lsgrain_cli>
         ${PROJECT_SOURCE_DIR}/scripts ${CMAKE_CURRENT_BINARY_DIR}/cli_paraview_state)
set_tests_properties(cli.paraview_state PROPERTIES LABELS cli SKIP_RETURN_CODE 77 TIMEOUT 300)
# Headless Blender imports an abraded particle's .vdb and meshes A30.0 (docs/dcc.md); skipped without blender.
add_test(NAME cli.blender_vdb COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/blender_vdb.sh $<TARGET_FILE:lsgrain_cli>
         ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli_blender_vdb)
set_tests_properties(cli.blender_vdb PROPERTIES LABELS cli SKIP_RETURN_CODE 77)
# The sphere control case against YADE on the same protocol (~8 min): a long validation.
add_test(NAME long:reference.sphere_control_yade COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/sphere_control_yade.sh
         $<TARGET_FILE:lsgrain_cli> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/sphere_control)
set_tests_properties(long:reference.sphere_control_yade PROPERTIES LABELS long SKIP_RETURN_CODE 77)
endif()

# docs/architecture.md's layer table and OpenVDB list against every #include line (no build needed).
find_package(Python3 COMPONENTS Interpreter QUIET)
if(Python3_Interpreter_FOUND)
  add_test(NAME architecture COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check_architecture.py ${PROJECT_SOURCE_DIR})
  set_tests_properties(architecture PROPERTIES LABELS unit)
endif()

# find_package(lsgrain) from a user's project: install to a scratch prefix, build a consumer.
# Then the installed lsgrain, lsgrain-liggghts and `import lsgrain` run from the prefix with no
# LD_LIBRARY_PATH (relative RPATHs).
set(LSGRAIN_CONSUMER_ARGS)
if(TARGET lsgrain_python)
  list(APPEND LSGRAIN_CONSUMER_ARGS -DPYTHON=${LSGRAIN_PYTHON_EXECUTABLE} -DPYTHON_DIR=${LSGRAIN_PYTHON_INSTALL_DIR})
endif()
if(TARGET lsgrain_liggghts_driver)
  list(APPEND LSGRAIN_CONSUMER_ARGS -DLIGGGHTS=ON)
endif()
add_test(NAME install.consumer COMMAND ${CMAKE_COMMAND}
  -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
  -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_test ${LSGRAIN_CONSUMER_ARGS} -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.cmake)
set_tests_properties(install.consumer PROPERTIES LABELS install)

if(LSGRAIN_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

# The Python module against the library and the CLI (pytest, Debian python3-pytest).
if(TARGET lsgrain_python AND TARGET lsgrain_cli)
  add_test(NAME python.pytest
           COMMAND ${LSGRAIN_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python.pytest PROPERTIES LABELS python TIMEOUT 900 ENVIRONMENT
    "PYTHONPATH=$<TARGET_FILE_DIR:lsgrain_python>;LSGRAIN_CLI=$<TARGET_FILE:lsgrain_cli>;LSGRAIN_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
endif()

# LIGGGHTS with our styles against our engine, on 1, 2 and 4 MPI ranks
# pip install . into a fresh venv, offline: setup.py builds the library and module again with our
# CMake (build-pip/): 9.4 min in all here (pip 5.2 min with ccache hits, the venv 3 min; a 2-core machine at load 20): long.
if(TARGET lsgrain_python)
  add_test(NAME long:python.pip_install COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/python/pip_install.sh ${PROJECT_SOURCE_DIR}
           ${CMAKE_CURRENT_BINARY_DIR}/pip_install)
  set_tests_properties(long:python.pip_install PROPERTIES LABELS "long;python;install" SKIP_RETURN_CODE 77 TIMEOUT 1800)
endif()
# LIGGGHTS with our styles against our engine (issue 16), on 1, 2 and 4 MPI ranks
# (--oversubscribe: this machine has 2 cores; mpi_yield_when_idle: ranks beyond the cores yield
# instead of spinning, 4 ranks 6.6x faster here; OMPI_ALLOW_RUN_AS_ROOT: CI runs as root).
if(LSGRAIN_HAVE_LIGGGHTS)
  add_executable(test_liggghts liggghts/test_liggghts.cpp liggghts/liggghts_session.cpp)
  target_link_libraries(test_liggghts PRIVATE lsgrain::liggghts)
  target_compile_options(test_liggghts PRIVATE -Wall -Wextra -Wno-unused-parameter -iquote ${LSGRAIN_LIGGGHTS_INCLUDE})
  set(LSGRAIN_LIGGGHTS_TMP ${CMAKE_CURRENT_BINARY_DIR}/liggghts_tmp)
  file(MAKE_DIRECTORY ${LSGRAIN_LIGGGHTS_TMP})
  set(mpirun ${MPIEXEC_EXECUTABLE} --oversubscribe ${MPIEXEC_NUMPROC_FLAG})
  foreach(np 1 2)
    file(MAKE_DIRECTORY ${LSGRAIN_LIGGGHTS_TMP}/pair_np${np})
    add_test(NAME liggghts.pair.np${np} COMMAND ${mpirun} ${np} $<TARGET_FILE:test_liggghts> pair
             ${LSGRAIN_LIGGGHTS_TMP}/pair_np${np} ${PROJECT_SOURCE_DIR}/assets)
  endforeach()
  foreach(np 1 2 4)
    file(MAKE_DIRECTORY ${LSGRAIN_LIGGGHTS_TMP}/packing_np${np})
    add_test(NAME liggghts.packing.np${np} COMMAND ${mpirun} ${np} $<TARGET_FILE:test_liggghts> packing
             ${LSGRAIN_LIGGGHTS_TMP}/packing_np${np} ${PROJECT_SOURCE_DIR}/assets ${LSGRAIN_LIGGGHTS_TMP}/packing_np${np}.txt)
    set_tests_properties(liggghts.packing.np${np} PROPERTIES FIXTURES_SETUP liggghts_packing)
  endforeach()
  add_test(NAME liggghts.agree COMMAND $<TARGET_FILE:test_liggghts> agree ${LSGRAIN_LIGGGHTS_TMP}/packing_np1.txt
           ${LSGRAIN_LIGGGHTS_TMP}/packing_np2.txt ${LSGRAIN_LIGGGHTS_TMP}/packing_np4.txt)
  set_tests_properties(liggghts.agree PROPERTIES FIXTURES_REQUIRED liggghts_packing)
  add_test(NAME liggghts.settings COMMAND $<TARGET_FILE:test_liggghts> settings)
  set_tests_properties(liggghts.settings liggghts.pair.np1 liggghts.pair.np2 liggghts.packing.np1 liggghts.packing.np2 liggghts.packing.np4 liggghts.agree
                       PROPERTIES LABELS liggghts ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1;OMPI_MCA_mpi_yield_when_idle=1")
else()
  message(STATUS "lsgrain: the LIGGGHTS tests are skipped: LIGGGHTS or MPI not found")
endif()
if(LSGRAIN_HAVE_LIGGGHTS AND TARGET lsgrain_cli AND TARGET lsgrain_liggghts_driver)
  add_test(NAME liggghts.triaxial COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/liggghts/triaxial.sh $<TARGET_FILE:lsgrain_cli>
           $<TARGET_FILE:lsgrain_liggghts_driver> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/liggghts_triaxial)
  set_tests_properties(liggghts.triaxial PROPERTIES LABELS liggghts TIMEOUT 1800)
  add_test(NAME liggghts.usage COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/liggghts/usage.sh $<TARGET_FILE:lsgrain_liggghts_driver>)
  set_tests_properties(liggghts.usage PROPERTIES LABELS liggghts TIMEOUT 120)
  add_test(NAME liggghts.progress_log COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/progress_log.sh $<TARGET_FILE:lsgrain_cli>
           ${CMAKE_CURRENT_BINARY_DIR}/liggghts_progress_log $<TARGET_FILE:lsgrain_liggghts_driver>)
  set_tests_properties(liggghts.progress_log PROPERTIES LABELS liggghts)
  # 500 particles compressed to 100 kPa and sheared to 5 %, both engines, 2 ranks: the same bytes (~15 min).
  add_test(NAME long:liggghts.compression500 COMMAND bash -c
           "${PROJECT_SOURCE_DIR}/scripts/bench_liggghts.sh --particles 500 --strain 0.05 --ranks 2 | tee /dev/stderr | grep -q 'same bytes'")
  set_tests_properties(long:liggghts.compression500 PROPERTIES LABELS long TIMEOUT 3600 ENVIRONMENT "LSGRAIN_BUILD=${PROJECT_BINARY_DIR}")
endif()
