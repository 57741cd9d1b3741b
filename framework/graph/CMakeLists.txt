# The logical render graph needs no device: only the Vulkan headers for its enums and structs.
add_library(shadowlab_graph STATIC
    render_graph.cpp
    graph_compile.cpp
    graph_barriers.cpp
    graph_memory.cpp
    graph_dot.cpp
    usage.cpp
)
target_include_directories(shadowlab_graph PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shadowlab_graph PUBLIC Vulkan::Headers shadowlab_formats)
