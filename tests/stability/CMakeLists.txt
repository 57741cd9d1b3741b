add_executable(stability_tests stability_test.cpp)
target_compile_definitions(stability_tests PRIVATE SHADOWLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(stability_tests PRIVATE shadowlab_app shadowlab_test_scenes shadowlab_gpu_test_env GTest::gtest_main)
gtest_discover_tests(stability_tests PROPERTIES ENVIRONMENT "XDG_RUNTIME_DIR=/tmp" LABELS gpu DISCOVERY_TIMEOUT 60)
