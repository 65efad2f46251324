cmake_minimum_required(VERSION 3.18)
project(lsgrain VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(LSGRAIN_BUILD_TESTS "Build the Catch2 tests" ON)
option(LSGRAIN_BUILD_APPS "Build the lsgrain command-line tool" ON)
option(LSGRAIN_BUILD_PYTHON "Build the Python module (pybind11)" ON)
option(LSGRAIN_BUILD_FUZZERS "Build the libFuzzer targets (clang; scripts/sanitize.sh)" OFF)
option(LSGRAIN_WITH_LIGGGHTS "Build lsgrain-liggghts where LIGGGHTS and MPI are installed (docs/scale-out.md)" ON)
# Unity build: sources compiled in batches of 8, so OpenVDB's headers (~6 s each time at -O3) are
# parsed once a batch, not once a file: the lsgrain command builds in ~3.3 min instead of ~7.5 on
# 2 cores (README). -DLSGRAIN_UNITY_BUILD=OFF compiles file by file (quicker rebuilds of one file).
option(LSGRAIN_UNITY_BUILD "Compile sources in batches (CMake unity build)" ON)
if(LSGRAIN_UNITY_BUILD AND NOT DEFINED CMAKE_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
endif()

# Debian ships OpenVDB's find module here (it needs boost-iostreams and Imath).
find_path(LSGRAIN_OPENVDB_MODULE_DIR FindOpenVDB.cmake
  PATHS /usr/lib/x86_64-linux-gnu/cmake/OpenVDB /usr/lib/cmake/OpenVDB /usr/local/lib/cmake/OpenVDB
        /usr/lib/aarch64-linux-gnu/cmake/OpenVDB
  NO_DEFAULT_PATH)
list(APPEND CMAKE_MODULE_PATH "${LSGRAIN_OPENVDB_MODULE_DIR}")
find_package(OpenVDB REQUIRED)
find_package(TBB REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(assimp REQUIRED)

include(GNUInstallDirs)
# Installed programs find liblsgrain beside them wherever the prefix is (a user prefix on a
# cluster, no LD_LIBRARY_PATH): a relative RPATH from the program's folder to the library folder.
file(RELATIVE_PATH LSGRAIN_BIN_TO_LIB ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR})
set(LSGRAIN_BIN_RPATH "\$ORIGIN/${LSGRAIN_BIN_TO_LIB}")
add_subdirectory(lib)
if(LSGRAIN_BUILD_PYTHON)
  add_subdirectory(lib/python)
endif()
if(LSGRAIN_BUILD_APPS)
  add_subdirectory(apps)
endif()
if(LSGRAIN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Package config so that find_package(lsgrain) works for users.
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/lsgrainConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/lsgrainConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/lsgrain)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/lsgrainConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/lsgrainConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/lsgrainConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/lsgrain)
install(EXPORT lsgrainTargets NAMESPACE lsgrain::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/lsgrain)
