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
gtest_discover_tests(graph_tests)
