# The conformance suite over every registered technique (no per-technique code): parameters
# round-trip through --set, sweep files and viewer configs, each value renders or is refused in
# one sentence, every declared parameter is read.
add_executable(conformance_tests conformance_test.cpp)
target_compile_definitions(conformance_tests PRIVATE SHADOWLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(conformance_tests PRIVATE shadowlab_app shadowlab_viewer_ui
    shadowlab_test_scenes shadowlab_gpu_test_env GTest::gtest_main)
shadowlab_gtest(conformance_tests LABELS gpu)
