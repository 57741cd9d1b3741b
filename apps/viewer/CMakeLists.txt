# The side-by-side technique viewer: GLFW window, Vulkan swapchain, Dear ImGui (Debian's
# libimgui-dev 1.86, whose static library carries the GLFW and Vulkan backends).
find_package(glfw3 REQUIRED)
find_library(SHADOWLAB_IMGUI_LIBRARY imgui REQUIRED)

# Config files, scripts and the parameter panel: no window, no GPU (tested in tests/viewer).
include(${CMAKE_CURRENT_SOURCE_DIR}/ui.cmake)

# One job a file: the window (window), the frame loop (viewer_app), the state (viewer_state),
# the panel and camera input (viewer_ui), the script player, the panes and their composition,
# the presenter and the swapchain.
add_library(shadowlab_viewer STATIC viewer_app.cpp window.cpp viewer_state.cpp viewer_ui.cpp
    script_player.cpp pane.cpp pane_overlay.cpp composition.cpp layout.cpp presenter.cpp
    swapchain.cpp
    reference_job.cpp)
target_include_directories(shadowlab_viewer PUBLIC ${PROJECT_SOURCE_DIR} /usr/include/imgui)
# The error view traces with the reference's library directly (on a worker thread) and draws
# the compare report's signed-error image.
target_link_libraries(shadowlab_viewer PUBLIC shadowlab_viewer_ui shadowlab_setup shadowlab_shadow
                      shadowlab_metrics shadowlab_reference_core shadowlab_compare glfw
                      Vulkan::Vulkan)

# The scene picker lists the project's scene files.
target_compile_definitions(shadowlab_viewer PRIVATE
    SHADOWLAB_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets/scenes")

add_executable(shadowlab-viewer main.cpp)
target_link_libraries(shadowlab-viewer PRIVATE shadowlab_viewer shadowlab_techniques)
