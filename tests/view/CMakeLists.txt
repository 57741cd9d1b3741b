# owned by framework/view: unit tests of the camera, controllers and light-space fitting.
add_executable(view_tests
    camera_test.cpp
    camera_controls_test.cpp
    light_space_test.cpp
)
target_link_libraries(view_tests PRIVATE shadowlab_view GTest::gtest_main)
shadowlab_gtest(view_tests)
