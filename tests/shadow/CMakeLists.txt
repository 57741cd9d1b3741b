add_executable(shadow_tests params_test.cpp registry_test.cpp study_test.cpp)
target_link_libraries(shadow_tests PRIVATE shadowlab_app GTest::gtest_main)
gtest_discover_tests(shadow_tests PROPERTIES ENVIRONMENT "XDG_RUNTIME_DIR=/tmp;SHADOWLAB_CACHE=${CMAKE_BINARY_DIR}/test-cache" DISCOVERY_TIMEOUT 60)
