# owned by framework/metrics: image I/O and atomic-write tests.
add_executable(metrics_tests
    atomic_file_test.cpp
    image_io_test.cpp
    visibility_error_test.cpp
    difference_image_test.cpp
    temporal_test.cpp
    flip_test.cpp
    data_picture_test.cpp
)
target_link_libraries(metrics_tests PRIVATE shadowlab_metrics GTest::gtest_main)
shadowlab_gtest(metrics_tests)
