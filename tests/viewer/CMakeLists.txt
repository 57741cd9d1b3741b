# The viewer's GPU-free pieces: saved layouts, scripts, the generated parameter panel
# (headless ImGui), the timing history's statistics and the flicker window.
# shadowlab_techniques: the registry holds the real techniques, whose declarations the tests
# validate against and draw; nothing here creates a device.
add_executable(viewer_tests viewer_config_test.cpp viewer_script_test.cpp param_panel_test.cpp
    history_stats_test.cpp flicker_window_test.cpp)
target_link_libraries(viewer_tests PRIVATE shadowlab_viewer_ui shadowlab_techniques
    GTest::gtest_main)
shadowlab_gtest(viewer_tests)

# The pane's reference key (no window, no device).
add_executable(viewer_pane_tests reference_key_test.cpp)
target_link_libraries(viewer_pane_tests PRIVATE shadowlab_viewer GTest::gtest_main)
shadowlab_gtest(viewer_pane_tests)

# The viewer itself, under Xvfb on lavapipe (one process: each case starts the viewer).
add_executable(viewer_app_tests viewer_app_test.cpp)
target_link_libraries(viewer_app_tests PRIVATE shadowlab_metrics GTest::gtest_main)
target_compile_definitions(viewer_app_tests PRIVATE SHADOWLAB_VIEWER="$<TARGET_FILE:shadowlab-viewer>"
    SHADOWLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(viewer_app_tests shadowlab-viewer)
shadowlab_gtest(viewer_app_tests LABELS gpu)

# A pane's flicker view on lavapipe: a reference traced per frame over a turning sun and the
# animated scene (a device, no window).
add_executable(viewer_pane_gpu_tests pane_flicker_test.cpp pane_overlay_test.cpp)
target_compile_definitions(viewer_pane_gpu_tests PRIVATE SHADOWLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(viewer_pane_gpu_tests PRIVATE shadowlab_viewer shadowlab_techniques
    shadowlab_gpu_test_env GTest::gtest_main)
shadowlab_gtest(viewer_pane_gpu_tests LABELS gpu)
