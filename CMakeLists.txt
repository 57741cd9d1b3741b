cmake_minimum_required(VERSION 3.25)
project(shadowlab VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(SHADOWLAB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SHADOWLAB_TESTS "Build the test suite" ON)

# -Wextra minus missing-field-initializers: `VkFooInfo x{VK_STRUCTURE_TYPE_FOO}` (zero the
# rest) is the idiomatic Vulkan initialisation and would warn on every struct.
# -Werror=switch: a value of an enum that a switch does not handle is a compile error (typed enum
# parameters, framework/shadow/params.h).
add_compile_options(-Wall -Wextra -Wno-missing-field-initializers -Werror=switch)
option(SHADOWLAB_FUZZ "Build the libFuzzer targets of the scene parsers (clang; scripts/fuzz.sh)" OFF)
if(SHADOWLAB_SANITIZE OR SHADOWLAB_FUZZ)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
    add_link_options(-fsanitize=address,undefined)
endif()
if(SHADOWLAB_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
        message(FATAL_ERROR "SHADOWLAB_FUZZ needs clang (libFuzzer): configure with CXX=clang++")
    endif()
    add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(Vulkan REQUIRED)
find_package(glm REQUIRED)
find_package(OpenEXR REQUIRED)
find_package(embree 3 REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(meshoptimizer REQUIRED)
find_package(nlohmann_json REQUIRED)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)

include(cmake/shaders.cmake)

add_subdirectory(framework)
add_subdirectory(techniques)
add_subdirectory(apps)
if(SHADOWLAB_FUZZ)
    add_subdirectory(tests/fuzz)
endif()
if(SHADOWLAB_TESTS)
    enable_testing()
    find_package(GTest REQUIRED)
    include(GoogleTest)
    add_subdirectory(tests)
endif()
