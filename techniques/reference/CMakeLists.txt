# The exact ray-traced reference (CPU, Embree): same-samples and truth modes, and its disk cache.
find_package(Threads REQUIRED)
add_library(shadowlab_reference_core STATIC
    embree_scene.cpp
    reference_tracer.cpp
    reference_cache.cpp)
target_include_directories(shadowlab_reference_core PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(shadowlab_reference_core PUBLIC cxx_std_20)
# embree is public: embree_scene.h exposes RTCScene for tests and tools that shoot their own rays.
target_link_libraries(shadowlab_reference_core
    PUBLIC embree shadowlab_scene shadowlab_metrics shadowlab_view glm::glm
    PRIVATE Threads::Threads)
# kTracerSourceHash (reference_cache.h's key): every source a traced result depends on apart from
# its inputs (scene, view, G-buffer, which the key holds). This folder (globbed: a new file
# re-runs CMake), the sampling rules, and the camera maths the truth's primary rays use.
file(GLOB tracer_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
list(APPEND tracer_sources
    ${PROJECT_SOURCE_DIR}/framework/shadow/sampling.h
    ${PROJECT_SOURCE_DIR}/framework/shadow/alpha.h
    ${PROJECT_SOURCE_DIR}/framework/scene/alpha_surface.h
    ${PROJECT_SOURCE_DIR}/framework/scene/alpha_surface.cpp
    ${PROJECT_SOURCE_DIR}/framework/render/frame_view.h
    ${PROJECT_SOURCE_DIR}/framework/view/camera.h
    ${PROJECT_SOURCE_DIR}/framework/view/camera.cpp
    ${PROJECT_SOURCE_DIR}/framework/view/light.h
    ${PROJECT_SOURCE_DIR}/framework/view/view_math.h
    ${PROJECT_SOURCE_DIR}/framework/view/view_math.cpp)
shadowlab_source_hash(TARGET shadowlab_reference_core HEADER generated/tracer_source_hash.h
    NAMESPACE shadowlab::reference VARIABLE kTracerSourceHash SOURCES ${tracer_sources})

# The reference as a registered shadow technique (apps link it through shadowlab_techniques).
add_library(shadowlab_technique_reference STATIC reference_technique.cpp)
target_link_libraries(shadowlab_technique_reference PUBLIC shadowlab_reference_core shadowlab_shadow)
shadowlab_technique(shadowlab_technique_reference)
