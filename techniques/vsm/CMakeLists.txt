# The virtual shadow map. The host layout (vsm_layout.cpp) is a library of its own, tested
# without a GPU; the technique library is linked whole for its registration object.
add_library(shadowlab_vsm_layout STATIC vsm_layout.cpp)
target_include_directories(shadowlab_vsm_layout PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shadowlab_vsm_layout PUBLIC shadowlab_view shadowlab_scene)

add_library(shadowlab_technique_vsm STATIC vsm_technique.cpp vsm_passes.cpp)
shadowlab_add_shaders(shadowlab_technique_vsm vsm_mark.comp vsm_alloc.comp vsm_bin.comp
    vsm_clear.vert vsm_density.comp)
# The casters' vertex stage without and with the alpha test's UV (light_depth_alpha.frag).
shadowlab_add_shader_variants(shadowlab_technique_vsm vsm_render.vert ALPHA_TEST opaque=0 alpha=1)
# Values of shadow_filter.glsl's SM_FILTER_* (the filters that read texels one by one).
shadowlab_add_shader_variants(shadowlab_technique_vsm vsm_apply.comp VSM_APPLY_FILTER
    hard=0 pcf=2 poisson=3)
target_link_libraries(shadowlab_technique_vsm PUBLIC shadowlab_vsm_layout
                      shadowlab_shadowmap_core)
# The alpha-tested casters use the shadow map's fragment stage, compiled by framework/render:
# its generated header, built before this library.
target_include_directories(shadowlab_technique_vsm PRIVATE ${PROJECT_BINARY_DIR}/framework/render)
add_dependencies(shadowlab_technique_vsm shadowlab_render)
shadowlab_technique(shadowlab_technique_vsm)
