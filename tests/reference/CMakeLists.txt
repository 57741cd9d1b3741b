add_executable(reference_tests
    analytic_test.cpp
    multisample_test.cpp
    sampling_test.cpp
    gbuffer_match_test.cpp
    cache_test.cpp
    timing_test.cpp
    reference_scenes.cpp)
shadowlab_add_shaders(reference_tests sampling_check.comp)
target_link_libraries(reference_tests PRIVATE shadowlab_test_scenes shadowlab_reference_core shadowlab_render
    shadowlab_gpu_test_env GTest::gtest_main)
gtest_discover_tests(reference_tests PROPERTIES ENVIRONMENT "XDG_RUNTIME_DIR=/tmp" DISCOVERY_TIMEOUT 60)
