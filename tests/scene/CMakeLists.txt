# scene_tests: loaders, validation (malformed corpus and hand-written files), scene files,
# procedural generators, spatial sort. Folders of external data are skipped when absent.
add_executable(scene_tests
    test_animation.cpp
    test_color_texture.cpp
    test_corpus.cpp
    test_foliage.cpp
    test_model_stage.cpp
    test_obj_alpha.cpp
    test_procedural.cpp
    test_real_scenes.cpp
    test_robustness.cpp
    test_scene_file.cpp
    test_validation.cpp
)
# shadowlab_metrics: its PNG writer makes the OBJ tests' map_d images.
target_link_libraries(scene_tests PRIVATE shadowlab_scene shadowlab_metrics GTest::gtest_main)
target_compile_definitions(scene_tests PRIVATE
    SHADOWLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
shadowlab_gtest(scene_tests TIMEOUT 300)
