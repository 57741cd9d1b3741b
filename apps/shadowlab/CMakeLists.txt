# What every command renders (a scene file or the built-in default, its camera and light); the
# comparison runner (apps/compare) uses it too.
add_library(shadowlab_setup STATIC scene_setup.cpp default_scene.cpp)
target_include_directories(shadowlab_setup PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shadowlab_setup PUBLIC shadowlab_scene shadowlab_view)

# The commit for --version, asked of git at every build (a configure-time value would go stale
# with each commit); the file changes only when the answer does.
find_package(Git QUIET)
set(version_cpp ${CMAKE_CURRENT_BINARY_DIR}/version.cpp)
add_custom_target(shadowlab_version
    COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -DOUT=${version_cpp}
            -DVERSION=${PROJECT_VERSION} -DGIT=${GIT_EXECUTABLE}
            -P ${PROJECT_SOURCE_DIR}/cmake/write_version.cmake
    BYPRODUCTS ${version_cpp}
    COMMENT "Asking git for the commit of --version"
    VERBATIM)

add_library(shadowlab_app STATIC cli.cpp cli_parser.cpp render_command.cpp bench_command.cpp
                                 compare_command.cpp sample_floor.cpp ${version_cpp})
add_dependencies(shadowlab_app shadowlab_version)
target_include_directories(shadowlab_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shadowlab_app PUBLIC shadowlab_setup shadowlab_compare shadowlab_shadow
                      shadowlab_techniques nlohmann_json::nlohmann_json)

# The per-sample floor of bench --floor.
shadowlab_add_shaders(shadowlab_app sample_floor.comp)

add_executable(shadowlab main.cpp)
target_link_libraries(shadowlab PRIVATE shadowlab_app)
