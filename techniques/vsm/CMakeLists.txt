# The virtual shadow map. The host layout (vsm_layout.cpp) is a library of its own, tested
# without a GPU; the technique library is linked whole for its registration object.
add_library(shadowlab_vsm_layout STATIC vsm_layout.cpp)
target_include_directories(shadowlab_vsm_layout PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shadowlab_vsm_layout PUBLIC shadowlab_view shadowlab_scene)

add_library(shadowlab_technique_vsm STATIC vsm_technique.cpp)
shadowlab_add_shaders(shadowlab_technique_vsm vsm_mark.comp vsm_alloc.comp vsm_bin.comp
    vsm_render.vert vsm_clear.vert)
# Values of shadow_filter.glsl's SM_FILTER_* (the filters that read texels one by one).
shadowlab_add_shader_variants(shadowlab_technique_vsm vsm_apply.comp VSM_APPLY_FILTER
    hard=0 pcf=2 poisson=3)
target_link_libraries(shadowlab_technique_vsm PUBLIC shadowlab_vsm_layout
                      shadowlab_shadowmap_core)
# Work in progress (issue #23): compiled always, registered only with SHADOWLAB_VSM_PREVIEW.
option(SHADOWLAB_VSM_PREVIEW "register the unfinished vsm technique" OFF)
if(SHADOWLAB_VSM_PREVIEW)
    target_compile_definitions(shadowlab_technique_vsm PRIVATE SHADOWLAB_VSM_PREVIEW)
endif()
shadowlab_technique(shadowlab_technique_vsm)
