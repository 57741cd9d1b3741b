# One filtered shadow map. The rendering component (shadow_map_renderer.h, caster_culling.h)
# and the filter library are a library of their own, so that cascades links it normally while
# the technique libraries are linked whole (for their registration objects).
add_library(shadowlab_shadowmap_core STATIC
    shadow_map_renderer.cpp
    map_samplers.cpp
    map_filter.cpp
    texel_density.cpp)
# The density debug image, for one map (a LightXform) or a CascadeSet's maps.
shadowlab_add_shader_variants(shadowlab_shadowmap_core texel_density.comp DENSITY_CASCADES
    single=0 cascades=1)
target_link_libraries(shadowlab_shadowmap_core PUBLIC shadowlab_shadow shadowlab_render)

add_library(shadowlab_technique_shadowmap STATIC shadowmap_technique.cpp)
# The moments of the filterable maps: EVSM (RGBA32F) and MSM (RGBA16_UNORM).
shadowlab_add_shader_variants(shadowlab_technique_shadowmap moments.comp SM_MOMENTS evsm=0 msm=1)
shadowlab_add_shader_variants(shadowlab_technique_shadowmap moments_blur.comp SM_MOMENTS
    evsm=0 msm=1)
# Values of shadow_filter.glsl's SM_FILTER_*.
shadowlab_add_shader_variants(shadowlab_technique_shadowmap shadowmap_apply.comp SM_APPLY_FILTER
    hard=0 pcf2x2=1 pcf=2 poisson=3 evsm=4 msm=5)
target_link_libraries(shadowlab_technique_shadowmap PUBLIC shadowlab_shadowmap_core)
shadowlab_technique(shadowlab_technique_shadowmap)
