add_subdirectory(arm)
