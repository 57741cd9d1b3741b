add_executable(render_tests gbuffer_test.cpp bounds_test.cpp graph_gpu_test.cpp test_scenes.cpp)
target_link_libraries(render_tests PRIVATE shadowlab_render shadowlab_gpu_test_env GTest::gtest_main)
gtest_discover_tests(render_tests PROPERTIES ENVIRONMENT "XDG_RUNTIME_DIR=/tmp" LABELS gpu DISCOVERY_TIMEOUT 60)
