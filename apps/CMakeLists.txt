add_subdirectory(ggk)
