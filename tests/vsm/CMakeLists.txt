# The host layout without a device, and the technique on the device.
add_executable(vsm_layout_tests vsm_layout_test.cpp)
target_link_libraries(vsm_layout_tests PRIVATE shadowlab_vsm_layout GTest::gtest_main)
shadowlab_gtest(vsm_layout_tests)
add_executable(vsm_tests vsm_test.cpp)
target_link_libraries(vsm_tests PRIVATE shadowlab_app shadowlab_gpu_test_env GTest::gtest_main)
shadowlab_gtest(vsm_tests LABELS gpu)
