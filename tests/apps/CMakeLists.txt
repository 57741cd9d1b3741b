add_executable(app_tests render_command_test.cpp bench_command_test.cpp)
target_link_libraries(app_tests PRIVATE shadowlab_app GTest::gtest_main)
target_compile_definitions(app_tests PRIVATE SHADOWLAB_BINARY="$<TARGET_FILE:shadowlab>"
    SHADOWLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(app_tests shadowlab)
shadowlab_gtest(app_tests LABELS gpu)

# The command-line conventions; the binary only, and no device.
add_executable(cli_tests cli_test.cpp)
target_link_libraries(cli_tests PRIVATE GTest::gtest_main)
target_include_directories(cli_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(cli_tests PRIVATE SHADOWLAB_BINARY="$<TARGET_FILE:shadowlab>")
add_dependencies(cli_tests shadowlab)
shadowlab_gtest(cli_tests)

# Bare models on their stage (ground, framing, side sun) show their shadows; base-colour
# textures reach the lit image. The external models are skipped without ../shared.
add_executable(stage_tests bare_model_test.cpp)
target_link_libraries(stage_tests PRIVATE shadowlab_app shadowlab_gpu_test_env GTest::gtest_main)
target_compile_definitions(stage_tests PRIVATE SHADOWLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
shadowlab_gtest(stage_tests LABELS gpu TIMEOUT 900)
