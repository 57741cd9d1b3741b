# Techniques, one folder each. Each folder defines a static library and hands it to
# shadowlab_technique(); the apps link `shadowlab_techniques`, which takes every technique
# whole so that its SHADOWLAB_REGISTER_TECHNIQUE object survives linking.
add_library(shadowlab_techniques INTERFACE)
function(shadowlab_technique target)
    target_link_libraries(shadowlab_techniques INTERFACE "$<LINK_LIBRARY:WHOLE_ARCHIVE,${target}>")
endfunction()

foreach(dir reference izb shadowmap cascades)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
        add_subdirectory(${dir})
    endif()
endforeach()
