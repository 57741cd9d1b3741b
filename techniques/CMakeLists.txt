# Techniques, one folder each, found here rather than listed: a folder with a CMakeLists.txt
# is a technique. Each defines a static library and hands it to shadowlab_technique(); the apps
# link `shadowlab_techniques`, which takes every technique whole so that its
# SHADOWLAB_REGISTER_TECHNIQUE object survives linking. CONFIGURE_DEPENDS: a new folder
# re-runs CMake at the next build, so an existing build tree picks it up.
add_library(shadowlab_techniques INTERFACE)
function(shadowlab_technique target)
    target_link_libraries(shadowlab_techniques INTERFACE "$<LINK_LIBRARY:WHOLE_ARCHIVE,${target}>")
endfunction()

file(GLOB technique_lists CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
foreach(list ${technique_lists})
    get_filename_component(dir ${list} DIRECTORY)
    add_subdirectory(${dir})
endforeach()
