# The report writer: results.json -> index.html, results.csv, gnuplot plots. No GPU, no scenes.
# The document's own helpers (results.cpp: withoutTimings; cost_model.cpp: the fitted cost
# model results.json carries) are here too, so their tests need no GPU either.
add_library(shadowlab_report STATIC
    results.cpp
    cost_model.cpp
    report.cpp
    pareto.cpp
    report_data.cpp
    metrics_decl.cpp
    report_csv.cpp
    studies.cpp
    process.cpp
    gnuplot.cpp
    video.cpp
    report_plots.cpp
    report_error_time.cpp
    plot_style.cpp
    paper_figures.cpp
    front_check.cpp
    report_scaling.cpp
    report_html.cpp
    report_html_view.cpp
    report_html_text.cpp
    report_html_cost.cpp
    report_cost_plots.cpp
    report_motion.cpp
    report_html_motion.cpp
)
target_include_directories(shadowlab_report PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shadowlab_report PUBLIC shadowlab_metrics shadowlab_study nlohmann_json::nlohmann_json)

# The runner: sweep files, measuring each run, the run store (resume, shards, merge).
add_library(shadowlab_compare STATIC sweep_file.cpp run_store.cpp duality.cpp run_images.cpp
    sequence_runner.cpp compare_runner.cpp)
target_include_directories(shadowlab_compare PUBLIC ${PROJECT_SOURCE_DIR})
# Techniques come through the registry only: the executables link shadowlab_techniques.
target_link_libraries(shadowlab_compare PUBLIC shadowlab_report shadowlab_setup shadowlab_shadow)
target_compile_definitions(shadowlab_compare PRIVATE
    SHADOWLAB_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets/scenes")
# The built-in sweep is assets/sweeps/default.json, embedded (an edit re-runs CMake).
set(default_sweep ${PROJECT_SOURCE_DIR}/assets/sweeps/default.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${default_sweep})
file(READ ${default_sweep} SHADOWLAB_DEFAULT_SWEEP)
configure_file(default_sweep.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/default_sweep.h @ONLY)
target_include_directories(shadowlab_compare PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
# The build a report names: the commit at configure time (a clean checkout in CI) and the type.
execute_process(COMMAND git describe --always --dirty WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE SHADOWLAB_GIT_ID OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET)
if(NOT SHADOWLAB_GIT_ID)
    set(SHADOWLAB_GIT_ID "unknown commit")
endif()
set_source_files_properties(compare_runner.cpp PROPERTIES COMPILE_DEFINITIONS
    SHADOWLAB_BUILD_ID="${SHADOWLAB_GIT_ID} ${CMAKE_BUILD_TYPE} ${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}")
