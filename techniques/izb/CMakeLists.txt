# Frustum-traced irregular z-buffer.
add_library(shadowlab_technique_izb STATIC izb_technique.cpp)
shadowlab_add_shaders(shadowlab_technique_izb izb_build.comp izb_cull.vert izb_cull.frag izb_traverse.vert
    izb_traverse.geom izb_traverse_tri.geom izb_traverse.frag izb_resolve.comp izb_fit.comp izb_stats.comp)
target_link_libraries(shadowlab_technique_izb PUBLIC shadowlab_shadow)
shadowlab_technique(shadowlab_technique_izb)
