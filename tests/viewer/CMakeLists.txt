# The viewer's GPU-free pieces: saved layouts, scripts and the generated parameter panel
# (headless ImGui).
# shadowlab_techniques: the registry holds the real techniques, whose declarations the tests
# validate against and draw; nothing here creates a device.
add_executable(viewer_tests viewer_config_test.cpp viewer_script_test.cpp param_panel_test.cpp)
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
