# owned by framework/graph; defines graph_tests (GPU-free)
add_executable(graph_tests
    culling_test.cpp
    ordering_test.cpp
    barrier_test.cpp
    memory_test.cpp
    error_test.cpp
    random_graph_test.cpp
    dot_test.cpp
    handle_types_test.cpp
)
target_link_libraries(graph_tests PRIVATE shadowlab_graph GTest::gmock GTest::gtest_main)
shadowlab_gtest(graph_tests)

# UsageFor's compile-time check: usage_compile_check.cpp with CASE 0 must compile, and every other
# case must fail with UsageFor's diagnostic (naming usageIsForTheOtherResourceType), not merely
# fail. Syntax only, so each takes about a second.
get_target_property(graph_check_includes Vulkan::Headers INTERFACE_INCLUDE_DIRECTORIES)
if(NOT graph_check_includes)
    set(graph_check_includes "")
endif()
list(REMOVE_ITEM graph_check_includes ${CMAKE_CXX_IMPLICIT_INCLUDE_DIRECTORIES})
list(PREPEND graph_check_includes ${PROJECT_SOURCE_DIR})
list(TRANSFORM graph_check_includes PREPEND "-I")
foreach(check_case RANGE 7)
    add_test(NAME graph_usage_compile_check_${check_case}
             COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only ${graph_check_includes}
                     -DCASE=${check_case} ${CMAKE_CURRENT_SOURCE_DIR}/usage_compile_check.cpp)
    shadowlab_test_environment(graph_usage_compile_check_${check_case} graph_usage_compile_check)
    if(check_case GREATER 0)
        set_tests_properties(graph_usage_compile_check_${check_case} PROPERTIES
                             PASS_REGULAR_EXPRESSION "usageIsForTheOtherResourceType")
    endif()
endforeach()
