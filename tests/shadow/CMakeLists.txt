# The closed-form visibility oracle (closed_form.h) and its scenes, shared with the GPU tests.
add_library(shadowlab_closed_form STATIC closed_form.cpp closed_form_geometry.cpp closed_form_scenes.cpp)
target_include_directories(shadowlab_closed_form PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shadowlab_closed_form PUBLIC shadowlab_shadow shadowlab_test_scenes)

add_executable(shadow_tests params_test.cpp registry_test.cpp study_test.cpp closed_form_test.cpp)
target_link_libraries(shadow_tests PRIVATE shadowlab_app shadowlab_closed_form GTest::gtest_main)
shadowlab_gtest(shadow_tests)
