add_subdirectory(compare)
add_subdirectory(shadowlab)
add_subdirectory(viewer)
