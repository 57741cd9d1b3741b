# One filtered shadow map. The rendering component (shadow_map_renderer.h, caster_culling.h)
# and the filter library are a library of their own, so that cascades links it normally while
# the technique libraries are linked whole (for their registration objects).
add_library(shadowlab_shadowmap_core STATIC
    shadow_map_renderer.cpp
    caster_culling.cpp)
shadowlab_add_shaders(shadowlab_shadowmap_core caster_cull.comp)
target_link_libraries(shadowlab_shadowmap_core PUBLIC shadowlab_shadow shadowlab_render)

add_library(shadowlab_technique_shadowmap STATIC shadowmap_technique.cpp)
shadowlab_add_shaders(shadowlab_technique_shadowmap
    shadowmap_apply.comp evsm_moments.comp evsm_blur.comp)
target_link_libraries(shadowlab_technique_shadowmap PUBLIC shadowlab_shadowmap_core)
shadowlab_technique(shadowlab_technique_shadowmap)
