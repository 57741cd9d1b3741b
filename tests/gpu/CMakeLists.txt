add_library(shadowlab_gpu_test_env STATIC gpu_test_env.cpp)
target_include_directories(shadowlab_gpu_test_env PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shadowlab_gpu_test_env PUBLIC shadowlab_gpu GTest::gtest)

add_executable(gpu_tests device_test.cpp spirv_reflect_test.cpp allocation_check_test.cpp)
# shadowlab_shadow: FrameRunner::checkFrameSize, what every frame allocates.
target_link_libraries(gpu_tests PRIVATE shadowlab_gpu_test_env shadowlab_shadow GTest::gtest_main)
shadowlab_gtest(gpu_tests LABELS gpu)
shadowlab_add_shaders(gpu_tests fill.comp reflect.comp)
