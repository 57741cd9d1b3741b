add_executable(app_tests render_command_test.cpp bench_command_test.cpp)
target_link_libraries(app_tests PRIVATE shadowlab_app GTest::gtest_main)
target_compile_definitions(app_tests PRIVATE SHADOWLAB_BINARY="$<TARGET_FILE:shadowlab>"
    SHADOWLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(app_tests shadowlab)
shadowlab_gtest(app_tests LABELS gpu)
