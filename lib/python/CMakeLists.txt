# The Python module `lsgrain` (docs/python.md): pybind11 (Debian pybind11-dev, python3-dev) over
# the library. Built into ${build}/python: `PYTHONPATH=build/python /usr/bin/python3 -c "import lsgrain"`.
# Installed to the Python site directory under the prefix (Debian's layout; override with
# LSGRAIN_PYTHON_INSTALL_DIR).
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)  # Debian's Python, which has numpy (not a pyenv shim)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python COMPONENTS Interpreter Development.Module REQUIRED)
find_package(pybind11 CONFIG REQUIRED)
set(LSGRAIN_PYTHON_EXECUTABLE ${Python_EXECUTABLE} CACHE INTERNAL "the Python the module is built for (tests)")

pybind11_add_module(lsgrain_python MODULE NO_EXTRAS module.cpp grid.cpp abrasion.cpp triaxial.cpp)
set_target_properties(lsgrain_python PROPERTIES OUTPUT_NAME lsgrain
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_link_libraries(lsgrain_python PRIVATE lsgrain::lsgrain)
target_compile_options(lsgrain_python PRIVATE -Wall -Wextra)
# Only PyInit_lsgrain is exported (module.map): our copies of OpenVDB's template symbols must not
# capture libopenvdb's own, even those GCC emits as unique symbols under -fvisibility=hidden
# (openvdb::initialize then crashes; lib/lsgrain.map).
target_link_options(lsgrain_python PRIVATE "-Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/module.map")
set_target_properties(lsgrain_python PROPERTIES LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/module.map)

set(LSGRAIN_PYTHON_INSTALL_DIR "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where `lsgrain` is installed, relative to the prefix")
# The installed module finds liblsgrain in the prefix's library folder (a relative RPATH).
if(IS_ABSOLUTE "${LSGRAIN_PYTHON_INSTALL_DIR}")
  set(LSGRAIN_PYTHON_FULL_DIR "${LSGRAIN_PYTHON_INSTALL_DIR}")
else()
  set(LSGRAIN_PYTHON_FULL_DIR "${CMAKE_INSTALL_PREFIX}/${LSGRAIN_PYTHON_INSTALL_DIR}")
endif()
file(RELATIVE_PATH LSGRAIN_PYTHON_TO_LIB ${LSGRAIN_PYTHON_FULL_DIR} ${CMAKE_INSTALL_FULL_LIBDIR})
set_target_properties(lsgrain_python PROPERTIES INSTALL_RPATH "\$ORIGIN/${LSGRAIN_PYTHON_TO_LIB}")
install(TARGETS lsgrain_python LIBRARY DESTINATION ${LSGRAIN_PYTHON_INSTALL_DIR})
