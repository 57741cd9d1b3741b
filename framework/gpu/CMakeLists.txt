add_library(shadowlab_gpu STATIC
    device.cpp
    resources.cpp
    pipeline.cpp
    queries.cpp
    frame_submitter.cpp)
target_include_directories(shadowlab_gpu PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shadowlab_gpu PUBLIC Vulkan::Vulkan)
