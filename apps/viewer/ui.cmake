# The viewer's GPU-free pieces: the saved layout (viewer_config), the script parser
# (viewer_script; its player is in shadowlab_viewer), the parameter panel (param_panel), the
# timing history's statistics (history_stats) and the flicker view's window (flicker_window). A
# library of their own so tests/viewer builds them without a window or device.
# Included from apps/viewer/CMakeLists.txt; paths are relative to this file so that any
# CMakeLists may include it.
add_library(shadowlab_viewer_ui STATIC
    ${CMAKE_CURRENT_LIST_DIR}/viewer_config.cpp
    ${CMAKE_CURRENT_LIST_DIR}/viewer_script.cpp
    ${CMAKE_CURRENT_LIST_DIR}/param_panel.cpp
    ${CMAKE_CURRENT_LIST_DIR}/history_stats.cpp
    ${CMAKE_CURRENT_LIST_DIR}/flicker_window.cpp
)
target_include_directories(shadowlab_viewer_ui PUBLIC ${PROJECT_SOURCE_DIR})
# Debian's libimgui-dev 1.86. SYSTEM: -Wall -Wextra stays about our code. The core of the .a
# needs libm and Debian's libstb (it is built against the system stb_rect_pack and
# stb_truetype); its backends (glfw, vulkan, ...) are separate objects the linker leaves out
# unless something calls them.
target_include_directories(shadowlab_viewer_ui SYSTEM PUBLIC /usr/include/imgui)
target_link_libraries(shadowlab_viewer_ui PUBLIC
    shadowlab_shadow shadowlab_view shadowlab_metrics shadowlab_scene
    nlohmann_json::nlohmann_json imgui stb m)
# The built-in panes are assets/viewer/default_panes.json, embedded (an edit re-runs CMake).
set(default_panes ${PROJECT_SOURCE_DIR}/assets/viewer/default_panes.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${default_panes})
file(READ ${default_panes} SHADOWLAB_DEFAULT_PANES)
configure_file(${CMAKE_CURRENT_LIST_DIR}/default_panes.h.in
               ${CMAKE_CURRENT_BINARY_DIR}/generated/default_panes.h @ONLY)
target_include_directories(shadowlab_viewer_ui PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
