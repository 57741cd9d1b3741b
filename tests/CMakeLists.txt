# One test executable per source folder, mirroring the source tree; every folder here with a
# CMakeLists.txt is built (found, not listed: a new folder needs no edit here, and
# CONFIGURE_DEPENDS re-runs CMake when one appears). SHADOWLAB_TEST_ONLY="a;b" builds only
# those (the sanitizer and device builds).
# GPU tests run on lavapipe with validation layers; any validation error fails the test.
set(SHADOWLAB_TEST_ONLY "" CACHE STRING "Test folders to build; empty: every folder")

# Every test runs with its own reference cache (techniques/reference/reference_cache.h):
# SHADOWLAB_CACHE=<build>/test-cache/<binary>, so no test reads or writes ~/.cache and no two
# test binaries share entries (processes they start inherit it). Register GoogleTest binaries
# with shadowlab_gtest() and other tests with add_test() and shadowlab_test_environment();
# TestIsolation.EveryTestHasItsOwnCache (tests/reference) checks every registered test.
# The variables are single-valued properties: gtest_discover_tests flattens a list-valued
# ENVIRONMENT ("A=1;B=2"), and its tests then kept only A=1 (and lost their LABELS).
function(shadowlab_test_properties out binary)
    set(${out} ENVIRONMENT XDG_RUNTIME_DIR=/tmp
        ENVIRONMENT_MODIFICATION SHADOWLAB_CACHE=set:${CMAKE_BINARY_DIR}/test-cache/${binary}
        PARENT_SCOPE)
endfunction()

# shadowlab_gtest(target [LABELS label] [TIMEOUT seconds]): one test per test case.
function(shadowlab_gtest target)
    cmake_parse_arguments(arg "" "LABELS;TIMEOUT" "" ${ARGN})
    shadowlab_test_properties(props ${target})
    if(arg_LABELS)
        list(APPEND props LABELS ${arg_LABELS})
    endif()
    if(arg_TIMEOUT)
        list(APPEND props TIMEOUT ${arg_TIMEOUT})
    endif()
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES ${props})
endfunction()

# shadowlab_test_environment(test binary [VAR=value ...]): the same for a test made by
# add_test(), whose cache is named `binary`; extra variables go into its ENVIRONMENT.
function(shadowlab_test_environment test binary)
    shadowlab_test_properties(props ${binary})
    list(GET props 1 environment)
    list(APPEND environment ${ARGN})
    list(GET props 3 cache)
    set_tests_properties(${test} PROPERTIES ENVIRONMENT "${environment}"
                         ENVIRONMENT_MODIFICATION "${cache}")
endfunction()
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
