add_library(shadowlab_app STATIC cli.cpp render_command.cpp bench_command.cpp scene_setup.cpp default_scene.cpp)
target_include_directories(shadowlab_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shadowlab_app PUBLIC shadowlab_shadow shadowlab_techniques nlohmann_json::nlohmann_json)

add_executable(shadowlab main.cpp)
target_link_libraries(shadowlab PRIVATE shadowlab_app)
