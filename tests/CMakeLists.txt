# One test executable per framework folder, mirroring the source tree.
# GPU tests run on lavapipe with validation layers; any validation error fails the test.
set(SHADOWLAB_TEST_DIRS graph scene view metrics gpu render shadow reference izb shadowmap cascades stability apps compare viewer CACHE STRING
    "Test folders to build (a subset speeds up work on one folder)")
foreach(dir ${SHADOWLAB_TEST_DIRS})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
        add_subdirectory(${dir})
    endif()
endforeach()
