add_executable(izb_tests izb_test.cpp izb_spp32_test.cpp izb_coverage_lut_test.cpp
    izb_stress_view_test.cpp izb_work_test.cpp izb_closed_form_test.cpp izb_alpha_test.cpp
    izb_traverse_test.cpp)
target_compile_definitions(izb_tests PRIVATE SHADOWLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(izb_tests PRIVATE shadowlab_app shadowlab_test_scenes shadowlab_closed_form
    shadowlab_gpu_test_env GTest::gtest_main)
shadowlab_gtest(izb_tests LABELS gpu)
# scripts/device_check.sh --dry: the NVIDIA check's every step on this build and lavapipe.
add_test(NAME device_check_dry
         COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/device_check.sh --dry)
shadowlab_test_environment(device_check_dry device_check_dry SHADOWLAB_BUILD=${CMAKE_BINARY_DIR}
    OUT=${CMAKE_BINARY_DIR}/device-check-dry)
set_tests_properties(device_check_dry PROPERTIES LABELS gpu TIMEOUT 300)
