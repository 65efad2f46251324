add_subdirectory(lsgrain)
add_subdirectory(liggghts)
