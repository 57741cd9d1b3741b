add_subdirectory(shadowlab)
