# One test executable per source folder, mirroring the source tree; every folder here with a
# CMakeLists.txt is built (found, not listed: a new folder needs no edit here, and
# CONFIGURE_DEPENDS re-runs CMake when one appears). SHADOWLAB_TEST_ONLY="a;b" builds only
# those (the sanitizer and device builds).
# GPU tests run on lavapipe with validation layers; any validation error fails the test.
set(SHADOWLAB_TEST_ONLY "" CACHE STRING "Test folders to build; empty: every folder")
file(GLOB test_lists CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
foreach(list ${test_lists})
    get_filename_component(dir ${list} DIRECTORY)
    get_filename_component(name ${dir} NAME)
    # fuzz: the libFuzzer targets, built by clang with SHADOWLAB_FUZZ (scripts/fuzz.sh).
    if(name STREQUAL "fuzz" OR (SHADOWLAB_TEST_ONLY AND NOT name IN_LIST SHADOWLAB_TEST_ONLY))
        continue()
    endif()
    add_subdirectory(${dir})
endforeach()
