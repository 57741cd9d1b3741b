add_library(shadowlab_render STATIC
    gpu_alpha.cpp
    gpu_color.cpp
    gpu_scene.cpp
    gbuffer_pass.cpp
    light_depth_pass.cpp
    shade_pass.cpp
    bounds_pass.cpp
    draw_table.cpp
    readback.cpp
    prefix_sum.cpp
    light_fit_pass.cpp
    cascade_layout.cpp
    cascade_partition_pass.cpp
    caster_culling.cpp)
shadowlab_add_shaders(shadowlab_render gbuffer.vert gbuffer.frag shade.comp bounds.comp light_depth.vert prefix_sum_block.comp prefix_sum_add.comp light_fit.comp light_depth_xform.vert
    cascade_splits.comp cascade_partition.comp cascade_setup.comp caster_cull.comp)
shadowlab_add_shader_variant(shadowlab_render gbuffer.frag alpha ALPHA_TEST=1)
shadowlab_add_shader_variant(shadowlab_render gbuffer.frag color COLOR_TEXTURE=1)
shadowlab_add_shader_variant(shadowlab_render gbuffer.frag alpha_color ALPHA_TEST=1 COLOR_TEXTURE=1)
shadowlab_add_shader_variant(shadowlab_render light_depth.vert alpha ALPHA_TEST=1)
shadowlab_add_shader_variant(shadowlab_render light_depth_xform.vert alpha ALPHA_TEST=1)
shadowlab_add_shaders(shadowlab_render light_depth_alpha.frag)
target_include_directories(shadowlab_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shadowlab_render PUBLIC shadowlab_gpu shadowlab_graph_vk shadowlab_scene shadowlab_view glm::glm)
