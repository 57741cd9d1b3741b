# A CPU ray tracer as a contender (Embree every frame, timed): the reference's tracer without
# its cache.
add_library(shadowlab_technique_raytraced STATIC raytraced_technique.cpp)
target_link_libraries(shadowlab_technique_raytraced PUBLIC shadowlab_reference_core shadowlab_shadow)
shadowlab_technique(shadowlab_technique_raytraced)
