# Cascaded shadow maps; reuses techniques/shadowmap's culling and filter library.
add_library(shadowlab_technique_cascades STATIC
    cascades_technique.cpp)
shadowlab_add_shader_variants(shadowlab_technique_cascades cascades_apply.comp SM_APPLY_FILTER
    hard=0 pcf2x2=1 pcf=2 poisson=3 evsm=4 msm=5)
target_link_libraries(shadowlab_technique_cascades PUBLIC shadowlab_shadowmap_core)
shadowlab_technique(shadowlab_technique_cascades)
