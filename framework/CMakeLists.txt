add_subdirectory(view)
add_subdirectory(scene)
add_subdirectory(metrics)
add_subdirectory(graph)
add_subdirectory(gpu)
add_subdirectory(render)
add_subdirectory(shadow)

# The Vulkan executor of the render graph: kept out of shadowlab_graph so the graph's logic
# builds and is tested without a device.
add_library(shadowlab_graph_vk STATIC graph/executor.cpp)
target_link_libraries(shadowlab_graph_vk PUBLIC shadowlab_graph shadowlab_gpu)
