# Cascaded shadow maps; reuses techniques/shadowmap's culling and filter library.
add_library(shadowlab_technique_cascades STATIC
    cascade_layout.cpp
    cascades_technique.cpp)
shadowlab_add_shaders(shadowlab_technique_cascades
    cascade_splits.comp cascade_partition.comp cascade_setup.comp cascades_apply.comp
    cascade_density.comp)
target_link_libraries(shadowlab_technique_cascades PUBLIC shadowlab_shadowmap_core)
shadowlab_technique(shadowlab_technique_cascades)
