# Frustum-traced irregular z-buffer.
add_library(shadowlab_technique_izb STATIC
    izb_technique.cpp
    izb_info.cpp
    izb_pipelines.cpp
    izb_lists.cpp
    izb_traverse_passes.cpp
    izb_compute_traversal.cpp
    izb_stats_passes.cpp
    izb_hotspot.cpp
    izb_work_passes.cpp
    izb_coverage_lut.cpp)
shadowlab_add_shaders(shadowlab_technique_izb
    izb_count.comp izb_scatter.comp
    izb_traverse.vert izb_traverse.geom izb_traverse_tri.geom izb_traverse.frag
    izb_traverse_compact.frag izb_traverse_tiles.comp
    izb_resolve.comp izb_stats.comp izb_duality.comp izb_mask_image.comp
    izb_hotspot_count.comp izb_hotspot_setup.comp
    izb_work_lengths.comp izb_work_reduce.comp izb_work_pixels.comp)
# 32 spp: one pipeline per insertion and coverage mode (lavapipe's cost grows with shader size).
# One grid or layers (fit = cascades, hot spot): the one-grid builds read the light transform at
# a constant index (izb_layers.glsl).
shadowlab_add_shader_variants(shadowlab_technique_izb izb_build.comp IZB_LAYERED single=0 layered=1)
shadowlab_add_shader_variants(shadowlab_technique_izb izb_build32.comp IZB_VARIANT
    exact=0 approx=1 exact_layered=2 approx_layered=3)
shadowlab_add_shader_variants(shadowlab_technique_izb izb_traverse32.frag IZB_LUT exact=0 lut=1)
# izb.work: the traversal's counting variants (izb_work.glsl), so the timed shaders stay small.
shadowlab_add_shader_variant(shadowlab_technique_izb izb_traverse.frag work IZB_WORK=1)
shadowlab_add_shader_variant(shadowlab_technique_izb izb_traverse_compact.frag work IZB_WORK=1)
shadowlab_add_shader_variant(shadowlab_technique_izb izb_traverse32.frag exact_work IZB_LUT=0 IZB_WORK=1)
shadowlab_add_shader_variant(shadowlab_technique_izb izb_traverse32.frag lut_work IZB_LUT=1 IZB_WORK=1)
shadowlab_add_shader_variant(shadowlab_technique_izb izb_traverse.geom work IZB_WORK=1)
shadowlab_add_shader_variant(shadowlab_technique_izb izb_traverse_tri.geom work IZB_WORK=1)
# izb.alpha (izb_alpha.glsl): the traversal's alpha-testing variants, for scenes with
# alpha-tested meshes only, with and without izb.work's counts. The vertex and geometry stages
# pass UVs for either mode; each mode has fragment shaders of its own (exact: IZB_ALPHA=1,
# fragment: IZB_ALPHA=2).
shadowlab_add_shader_variant(shadowlab_technique_izb izb_traverse.vert alpha IZB_ALPHA=1)
foreach(work 0 1)
    set(suffix "")
    if(work)
        set(suffix "_work")
    endif()
    foreach(src izb_traverse.frag izb_traverse_compact.frag izb_traverse.geom izb_traverse_tri.geom)
        shadowlab_add_shader_variant(shadowlab_technique_izb ${src} alpha${suffix}
            IZB_ALPHA=1 IZB_WORK=${work})
    endforeach()
    foreach(src izb_traverse.frag izb_traverse_compact.frag)
        shadowlab_add_shader_variant(shadowlab_technique_izb ${src} alpha_fragment${suffix}
            IZB_ALPHA=2 IZB_WORK=${work})
    endforeach()
    foreach(lut 0 1)
        set(mode exact)
        if(lut)
            set(mode lut)
        endif()
        shadowlab_add_shader_variant(shadowlab_technique_izb izb_traverse32.frag
            ${mode}${suffix}_alpha IZB_LUT=${lut} IZB_WORK=${work} IZB_ALPHA=1)
        shadowlab_add_shader_variant(shadowlab_technique_izb izb_traverse32.frag
            ${mode}${suffix}_alpha_fragment IZB_LUT=${lut} IZB_WORK=${work} IZB_ALPHA=2)
    endforeach()
endforeach()
# izb.traverse = compute (izb_traverse.comp): one shader per list walk and alpha mode, as the
# fragment shaders.
foreach(phase 0 1)
    foreach(walk linked=0 compact=1 spp32=2 spp32_lut=3)
        string(REPLACE "=" ";" kv ${walk})
        list(GET kv 0 wname)
        list(GET kv 1 wvalue)
        set(v IZB_PHASE=${phase} IZB_WALK=${wvalue})
        shadowlab_add_shader_variant(shadowlab_technique_izb izb_traverse.comp
            phase${phase}_${wname} ${v} IZB_ALPHA=0)
        shadowlab_add_shader_variant(shadowlab_technique_izb izb_traverse.comp
            phase${phase}_${wname}_alpha ${v} IZB_ALPHA=1)
        shadowlab_add_shader_variant(shadowlab_technique_izb izb_traverse.comp
            phase${phase}_${wname}_alpha_fragment ${v} IZB_ALPHA=2)
    endforeach()
endforeach()
target_link_libraries(shadowlab_technique_izb PUBLIC shadowlab_shadow shadowlab_render)
shadowlab_technique(shadowlab_technique_izb)
