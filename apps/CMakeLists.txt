add_subdirectory(lsgrain)
