add_executable(shadowmap_tests shadowmap_test.cpp shadowmap_culling_test.cpp)
target_compile_definitions(shadowmap_tests PRIVATE SHADOWLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(shadowmap_tests PRIVATE shadowlab_app shadowlab_test_scenes shadowlab_gpu_test_env GTest::gtest_main)
gtest_discover_tests(shadowmap_tests PROPERTIES ENVIRONMENT "XDG_RUNTIME_DIR=/tmp" LABELS gpu DISCOVERY_TIMEOUT 60)
