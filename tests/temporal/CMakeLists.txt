# Shadows in motion: every technique over animated sequences (the scenes' own animation and a
# turning sun), judged per pixel against the reference of each frame (metrics::excessFlicker).
add_executable(temporal_tests sequence_test.cpp compare_sequence_test.cpp)
# The report's browser check (tests/compare/browser_check.h) opens the page with its videos.
target_include_directories(temporal_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/compare)
target_compile_definitions(temporal_tests PRIVATE SHADOWLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(temporal_tests PRIVATE shadowlab_app shadowlab_gpu_test_env GTest::gtest_main)
shadowlab_gtest(temporal_tests LABELS gpu TIMEOUT 900)
