# libFuzzer targets (LSGRAIN_BUILD_FUZZERS, clang only; scripts/sanitize.sh builds them), one per
# parser of outside input. ctest label "fuzz": fuzz.seeds writes the seed corpora with our own
# code, then each fuzz.<target> runs LSGRAIN_FUZZ_SECONDS on them (run_fuzzer.sh).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "LSGRAIN_BUILD_FUZZERS needs clang (libFuzzer)")
endif()
set(LSGRAIN_FUZZ_SECONDS 60 CACHE STRING "Seconds each fuzz target runs under ctest")
set(work ${CMAKE_CURRENT_BINARY_DIR})

add_library(lsgrain_fuzz_common STATIC fuzz_common.cpp)
target_link_libraries(lsgrain_fuzz_common PUBLIC lsgrain::lsgrain)
add_executable(lsgrain_fuzz_seeds make_seeds.cpp ../support.cpp)
target_link_libraries(lsgrain_fuzz_seeds PRIVATE lsgrain_fuzz_common)
target_compile_definitions(lsgrain_fuzz_seeds PRIVATE LSGRAIN_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
add_test(NAME fuzz.seeds COMMAND lsgrain_fuzz_seeds ${work}/seeds ${PROJECT_SOURCE_DIR})
set_tests_properties(fuzz.seeds PROPERTIES LABELS fuzz FIXTURES_SETUP fuzz_seeds)

function(lsgrain_fuzzer name source)
  add_executable(fuzz_${name} ${source})
  target_link_libraries(fuzz_${name} PRIVATE lsgrain_fuzz_common)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${name} PRIVATE ${ARGN})
  add_test(NAME fuzz.${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh
           $<TARGET_FILE:fuzz_${name}> ${name} ${LSGRAIN_FUZZ_SECONDS} ${work})
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz FIXTURES_REQUIRED fuzz_seeds
                       ENVIRONMENT "LSGRAIN_FUZZ_ARGS=-seed=1 ${fuzz_args_${name}}")
endfunction()
# A known out-of-memory input inside OpenVDB (docs/validation.md, "Sanitizers and fuzzing"):
# Transform::read allocates a string length read from the file (up to 4 GB). Forked, such inputs
# are set aside and the run goes on; a crash, leak or UB report still fails.
set(fuzz_args_vdb "-fork=1 -ignore_ooms=1")
foreach(ext stl obj ply off)
  lsgrain_fuzzer(mesh_${ext} fuzz_mesh.cpp "LSGRAIN_FUZZ_EXT=\".${ext}\"")
endforeach()
lsgrain_fuzzer(toml fuzz_toml.cpp)
lsgrain_fuzzer(vdb fuzz_vdb.cpp)
lsgrain_fuzzer(checkpoint fuzz_checkpoint.cpp)
lsgrain_fuzzer(grading fuzz_grading.cpp)
