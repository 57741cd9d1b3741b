add_executable(shadowmap_tests shadowmap_test.cpp shadowmap_culling_test.cpp)
target_compile_definitions(shadowmap_tests PRIVATE SHADOWLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(shadowmap_tests PRIVATE shadowlab_app shadowlab_test_scenes shadowlab_gpu_test_env GTest::gtest_main)
shadowlab_gtest(shadowmap_tests LABELS gpu)
# msm.h's closed forms: no device.
add_executable(msm_tests msm_test.cpp)
target_include_directories(msm_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(msm_tests PRIVATE glm::glm GTest::gtest_main)
shadowlab_gtest(msm_tests)
