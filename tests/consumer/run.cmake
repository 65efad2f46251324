# install lsgrain from BUILD_DIR into WORK_DIR/prefix, then configure, build and run the consumer,
# and run what was installed from the prefix with no LD_LIBRARY_PATH (the installed targets find
# liblsgrain through their relative RPATH): `lsgrain --version`, `lsgrain-liggghts` on a one-line
# input (when LIGGGHTS is ON) and `import lsgrain` from PYTHON_DIR (when PYTHON is set).
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
set(P ${WORK_DIR}/prefix)
set(clean_env ${CMAKE_COMMAND} -E env --unset=LD_LIBRARY_PATH --unset=PYTHONPATH)

# run_step(PATTERN COMMAND...): the command must exit 0 and, with a PATTERN, print a match.
function(run_step pattern)
  string(REPLACE ";" " " shown "${ARGN}")
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "step failed (${rc}): ${shown}\n${out}\n${err}")
  endif()
  if(pattern)
    if(NOT out MATCHES "${pattern}")
      message(FATAL_ERROR "step printed no /${pattern}/: ${shown}\n${out}\n${err}")
    endif()
    message(STATUS "ok: ${shown}\n${out}")
  endif()
endfunction()

run_step("" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${P})
run_step("" ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK_DIR}/build -DCMAKE_PREFIX_PATH=${P} -DCMAKE_BUILD_TYPE=Release)
run_step("" ${CMAKE_COMMAND} --build ${WORK_DIR}/build)
run_step("cube volume" ${WORK_DIR}/build/consumer)
run_step("^[0-9]+\\.[0-9]+\\.[0-9]+" ${clean_env} ${P}/bin/lsgrain --version)
if(LIGGGHTS)
  # a singleton run (no mpirun) of the LIGGGHTS front end; OMPI_ALLOW_RUN_AS_ROOT: CI runs as root
  file(WRITE ${WORK_DIR}/in.print "print \"lsgrain-liggghts started\"\n")
  run_step("lsgrain-liggghts started" ${clean_env} OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
           ${P}/bin/lsgrain-liggghts -in ${WORK_DIR}/in.print -log none)
endif()
if(PYTHON)
  file(WRITE ${WORK_DIR}/import.py
    "import lsgrain\n"
    "assert lsgrain.__file__.startswith('${P}/'), lsgrain.__file__\n"
    "print('import lsgrain', lsgrain.__version__, 'from', lsgrain.__file__, len(lsgrain.ra_bin_edges_m()), 'bin edges')\n")
  run_step("^import lsgrain [0-9.]+ from " ${clean_env} PYTHONPATH=${P}/${PYTHON_DIR} ${PYTHON} ${WORK_DIR}/import.py)
endif()
