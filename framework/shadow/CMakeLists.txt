# Study declarations (study.h) need no GPU: the report writer links them alone.
add_library(shadowlab_study STATIC study.cpp)
target_include_directories(shadowlab_study PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shadowlab_study PUBLIC nlohmann_json::nlohmann_json)

add_library(shadowlab_shadow STATIC params.cpp registry.cpp frame_runner.cpp measure.cpp)
target_include_directories(shadowlab_shadow PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shadowlab_shadow PUBLIC shadowlab_render shadowlab_metrics shadowlab_study
                      nlohmann_json::nlohmann_json)
