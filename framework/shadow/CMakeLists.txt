add_library(shadowlab_shadow STATIC params.cpp registry.cpp frame_runner.cpp measure.cpp)
target_include_directories(shadowlab_shadow PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shadowlab_shadow PUBLIC shadowlab_render shadowlab_metrics nlohmann_json::nlohmann_json)
