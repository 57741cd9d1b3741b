add_executable(shadow_tests params_test.cpp registry_test.cpp study_test.cpp)
target_link_libraries(shadow_tests PRIVATE shadowlab_app GTest::gtest_main)
shadowlab_gtest(shadow_tests)
