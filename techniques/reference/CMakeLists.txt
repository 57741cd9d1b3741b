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

# The reference as a registered shadow technique (apps link it through shadowlab_techniques).
add_library(shadowlab_technique_reference STATIC reference_technique.cpp)
target_link_libraries(shadowlab_technique_reference PUBLIC shadowlab_reference_core shadowlab_shadow)
shadowlab_technique(shadowlab_technique_reference)
