# Format facts only (no device): shared with the logical render graph.
add_library(shadowlab_formats STATIC formats.cpp)
target_include_directories(shadowlab_formats PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shadowlab_formats PUBLIC Vulkan::Headers)

# Shader interfaces read from SPIR-V (no device): Debian's SPIRV-Cross C library.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SPIRV_CROSS REQUIRED IMPORTED_TARGET spirv-cross-c-shared)
add_library(shadowlab_spirv STATIC spirv_reflect.cpp)
target_include_directories(shadowlab_spirv PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shadowlab_spirv PUBLIC Vulkan::Headers PRIVATE PkgConfig::SPIRV_CROSS)

add_library(shadowlab_gpu STATIC
    allocation_check.cpp
    device.cpp
    device_memory.cpp
    vk_check.cpp
    resources.cpp
    pipeline.cpp
    queries.cpp
    frame_submitter.cpp)
target_include_directories(shadowlab_gpu PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shadowlab_gpu PUBLIC Vulkan::Vulkan shadowlab_formats shadowlab_spirv)
