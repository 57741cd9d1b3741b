# One filtered shadow map. The rendering component (shadow_map_renderer.h, caster_culling.h)
# and the filter library are a library of their own, so that cascades links it normally while
# the technique libraries are linked whole (for their registration objects).
add_library(shadowlab_shadowmap_core STATIC
    shadow_map_renderer.cpp
    map_samplers.cpp
    map_filter.cpp
    moment_maps.cpp
    texel_density.cpp)
# The moments of the filterable maps (moment_maps.h): EVSM (RGBA32F) or MSM (RGBA16_UNORM), one
# map or an array.
set(moment_kinds evsm msm)  # SM_MOMENTS 0 and 1
foreach(kind RANGE 1)
    list(GET moment_kinds ${kind} name)
    foreach(array 0 1)
        set(variant ${name})
        if(array)
            set(variant ${name}_array)
        endif()
        foreach(src moments.comp moments_blur.comp)
            shadowlab_add_shader_variant(shadowlab_shadowmap_core ${src} ${variant}
                SM_MOMENTS=${kind} SM_MOMENTS_ARRAY=${array})
        endforeach()
    endforeach()
endforeach()
# The density debug image, for one map (a LightXform) or a CascadeSet's maps.
shadowlab_add_shader_variants(shadowlab_shadowmap_core texel_density.comp DENSITY_CASCADES
    single=0 cascades=1)
target_link_libraries(shadowlab_shadowmap_core PUBLIC shadowlab_shadow shadowlab_render)

add_library(shadowlab_technique_shadowmap STATIC shadowmap_technique.cpp)
# Values of shadow_filter.glsl's SM_FILTER_*.
shadowlab_add_shader_variants(shadowlab_technique_shadowmap shadowmap_apply.comp SM_APPLY_FILTER
    hard=0 pcf2x2=1 pcf=2 poisson=3 evsm=4 msm=5)
target_link_libraries(shadowlab_technique_shadowmap PUBLIC shadowlab_shadowmap_core)
shadowlab_technique(shadowlab_technique_shadowmap)
