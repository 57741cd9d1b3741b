# Hand-built test geometry, shared with the reference tests.
add_library(shadowlab_test_scenes STATIC test_scenes.cpp)
target_include_directories(shadowlab_test_scenes PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shadowlab_test_scenes PUBLIC shadowlab_scene)

add_executable(render_tests gbuffer_test.cpp bounds_test.cpp graph_gpu_test.cpp light_depth_test.cpp prefix_sum_test.cpp
    cascade_layout_test.cpp caster_culling_test.cpp)
target_link_libraries(render_tests PRIVATE shadowlab_test_scenes shadowlab_render shadowlab_gpu_test_env GTest::gtest_main)
shadowlab_gtest(render_tests LABELS gpu)
