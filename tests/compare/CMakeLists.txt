# The report writer, without a GPU: synthetic results documents, plots, the page in Chromium,
# and the cost model's fit.
add_executable(compare_report_tests report_test.cpp pareto_test.cpp report_browser_test.cpp
    cost_model_test.cpp report_cost_test.cpp metrics_decl_test.cpp video_test.cpp report_motion_test.cpp
    front_check_test.cpp plot_style_test.cpp paper_figures_test.cpp)
target_link_libraries(compare_report_tests PRIVATE shadowlab_report GTest::gtest_main)
# The browser test keeps its screenshot of the page as an artefact for people to look at.
target_compile_definitions(compare_report_tests PRIVATE
    SHADOWLAB_REPORT_SCREENSHOT="${CMAKE_BINARY_DIR}/test-artifacts/report_screenshot.png")
shadowlab_gtest(compare_report_tests)

# The runner: sweep files, the run store, and `shadowlab compare` end to end.
add_executable(compare_tests sweep_file_test.cpp run_store_test.cpp compare_command_test.cpp)
target_link_libraries(compare_tests PRIVATE shadowlab_compare shadowlab_techniques GTest::gtest_main)
target_compile_definitions(compare_tests PRIVATE SHADOWLAB_BINARY="$<TARGET_FILE:shadowlab>"
    SHADOWLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SHADOWLAB_COMPARE_SCREENSHOT="${CMAKE_BINARY_DIR}/test-artifacts/compare_report.png")
add_dependencies(compare_tests shadowlab)
# One process for the whole suite: the end-to-end cases share one full run (resume, shards and
# merge are compared with it), which a process per case would repeat.
add_test(NAME compare_tests COMMAND compare_tests)
shadowlab_test_environment(compare_tests compare_tests)
set_tests_properties(compare_tests PROPERTIES LABELS gpu TIMEOUT 1200)

# scripts/compare_parallel.sh (GNU parallel, two local shards at once) and compare_slurm.sh
# (bash -n, then three array tasks under a stand-in sbatch): each merged report must equal one
# unsharded run's results.csv apart from the timing columns (docs/COMPARE.md, "Sweeps across
# machines"). About 15 s on two cores; fails, not skips, without GNU parallel (setup.sh has it).
add_test(NAME compare_parallel
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/compare_parallel_test.sh ${PROJECT_SOURCE_DIR}
                 $<TARGET_FILE:shadowlab> ${CMAKE_BINARY_DIR}/compare-parallel)
shadowlab_test_environment(compare_parallel compare_parallel)
set_tests_properties(compare_parallel PROPERTIES LABELS gpu TIMEOUT 300)
