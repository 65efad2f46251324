# lsgrain-liggghts: the LIGGGHTS driver with our styles, where LIGGGHTS is installed.
if(LSGRAIN_HAVE_LIGGGHTS)
  add_executable(lsgrain_liggghts_driver main.cpp)
  set_target_properties(lsgrain_liggghts_driver PROPERTIES OUTPUT_NAME lsgrain-liggghts INSTALL_RPATH "${LSGRAIN_BIN_RPATH}")
  target_link_libraries(lsgrain_liggghts_driver PRIVATE lsgrain::liggghts)
  target_compile_options(lsgrain_liggghts_driver PRIVATE -Wall -Wextra -Wno-unused-parameter -iquote ${LSGRAIN_LIGGGHTS_INCLUDE})
  install(TARGETS lsgrain_liggghts_driver RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
