# Format facts only (no device): shared with the logical render graph.
add_library(shadowlab_formats STATIC formats.cpp)
target_include_directories(shadowlab_formats PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shadowlab_formats PUBLIC Vulkan::Headers)

add_library(shadowlab_gpu STATIC
    device.cpp
    device_memory.cpp
    vk_check.cpp
    resources.cpp
    pipeline.cpp
    queries.cpp
    frame_submitter.cpp)
target_include_directories(shadowlab_gpu PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shadowlab_gpu PUBLIC Vulkan::Vulkan shadowlab_formats)
