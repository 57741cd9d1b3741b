# One filtered shadow map; shadow_map_renderer.h is the rendering component cascades reuse.
add_library(shadowlab_technique_shadowmap STATIC
    shadow_map_renderer.cpp
    caster_culling.cpp
    shadowmap_technique.cpp)
shadowlab_add_shaders(shadowlab_technique_shadowmap
    shadowmap_apply.comp evsm_moments.comp evsm_blur.comp caster_cull.comp)
target_link_libraries(shadowlab_technique_shadowmap PUBLIC shadowlab_shadow shadowlab_render)
shadowlab_technique(shadowlab_technique_shadowmap)
