add_executable(reference_tests
    alpha_test.cpp
    analytic_test.cpp
    multisample_test.cpp
    sampling_test.cpp
    gbuffer_match_test.cpp
    cache_test.cpp
    test_isolation_test.cpp
    timing_test.cpp
    reference_scenes.cpp)
shadowlab_add_shaders(reference_tests sampling_check.comp)
target_link_libraries(reference_tests PRIVATE shadowlab_test_scenes shadowlab_reference_core shadowlab_render
    shadowlab_gpu_test_env nlohmann_json::nlohmann_json GTest::gtest_main)
# TestIsolation reads this build tree's test listing.
target_compile_definitions(reference_tests PRIVATE SHADOWLAB_CTEST="${CMAKE_CTEST_COMMAND}"
    SHADOWLAB_BUILD_DIR="${CMAKE_BINARY_DIR}")
shadowlab_gtest(reference_tests)

# The build step of the tracer's source hash (cmake/write_source_hash.cmake).
add_test(NAME reference_source_hash_check
         COMMAND ${CMAKE_COMMAND} -DSCRIPT=${PROJECT_SOURCE_DIR}/cmake/write_source_hash.cmake
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/source-hash-check
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/source_hash_check.cmake)
shadowlab_test_environment(reference_source_hash_check reference_source_hash_check)
