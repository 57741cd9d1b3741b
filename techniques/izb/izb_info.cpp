// The IZB's declaration: its parameters, outputs and studies, registered by name.

#include "framework/render/cascade_partition_pass.h"
#include "framework/shadow/registry.h"
#include "framework/shadow/sampling.h"
#include "techniques/izb/izb_technique.h"
#include "techniques/izb/izb_types.h"

namespace shadowlab::izb {

namespace {

using shadow::ParamDecl;
using Out = shadow::OutputDecl;
using Test = shadow::ParamTest;

// The paper's claim for layers and the hot spot, tested on every report that runs them.
const shadow::StudyDecl kLayerStudy{
    "layer_reduction",
    "Layers and hot spot",
    "Against one grid fitted to the samples (izb.fit=samples): the paper's claim is that layers "
    "and the hot spot cut the warp-model steps (simt_steps_w32) at a small cost in triangles and "
    "fragments.",
    {{"fit", Test::Op::Equal, "samples"}, {"hotspot", Test::Op::Equal, "0"}},
    {{"fit", Test::Op::Equal, "cascades"}, {"hotspot", Test::Op::NotEqual, "0"}},
    {"grid"},  // a different grid changes the steps by itself
    // cascades does nothing without layers, so the baseline may hold any value of it.
    {"fit", "cascades", "hotspot"},
    {"simt_steps_w32", "warp_steps"},
    {{"triangles_drawn", "triangles"}, {"traverse_fragments", "fragments"}},
};

const shadow::TechniqueInfo kIzb{
    "izb",
    "frustum-traced irregular z-buffer, 1 or 32 samples per pixel (Wyman et al. 2015/2016)",
    {
        ParamDecl::enumeration("spp", shadow::Spp::One,
                               "samples per pixel: 1 (the G-buffer sample) or 32 (the pixel's "
                               "footprint, antialiased: visibility = lit samples / 32; linked "
                               "layout)",
                               true),
        ParamDecl::resolution("grid", 0, 64, 8192,
                              "light-space grid resolution; auto = about one texel per eye pixel"),
        ParamDecl::enumeration(
            "insert", Insertion::Exact,
            "32 spp insertion: exact (every texel a sample falls in) or approx (the "
            "paper's 1-8 points along the footprint, traversal dilated by a texel; "
            "directional lights, exact where a footprint is too wide)")
            .when("spp", {"32"}),
        ParamDecl::enumeration(
            "coverage", Coverage::Exact,
            "32 spp coverage: exact (every sample tested against the triangle) or "
            "lut (the paper's 32x32 table of line masks: approximate; no faster on lavapipe)")
            .when("spp", {"32"}),
        ParamDecl::enumeration(
            "layout", Layout::Linked,
            "list layout: linked (the paper: atomic head exchange, node index = pixel) or "
            "compact (count, prefix sum, scatter: each texel's samples contiguous, shadow-ray "
            "origins inline)",
            true),
        ParamDecl::enumeration(
            "fit", Fit::Samples,
            "light frustum fitted to the scene bounds, on the GPU to the visible samples, or "
            "cascades: the samples split by view depth (izb.splits) into izb.cascades grids, "
            "each fitted to its partition (directional lights; spot lights use their cone; "
            "linked layout)",
            true),
        ParamDecl::integer("cascades", 4, 1, 8, "fit=cascades: number of grids (layers)", true)
            .when("fit", {"cascades"}),
        ParamDecl::real("hotspot", 0.0, 0.0, 1024.0,
                        "hot-spot reprojection: a tile of the fitted grid (1/64 of its side) "
                        "holding a list this long is hot, and the hot tiles' samples get a second "
                        "grid cropped to them (the threshold doubles until they fit half the "
                        "grid); 0 = off (fit=scene or samples, linked layout)",
                        true)
            .when("fit", {"scene", "samples"}),
        ParamDecl::enumerationOf("splits", render::SplitScheme::Practical,
                                 {render::SplitScheme::Uniform, render::SplitScheme::Logarithmic,
                                  render::SplitScheme::Practical},
                                 "fit=cascades: view-depth split scheme (as cascades.splits)")
            .when("fit", {"cascades"}),
        ParamDecl::real("lambda", 0.7, 0.0, 1.0,
                        "fit=cascades, practical splits: weight of the logarithmic split")
            .when("fit", {"cascades"}),
        ParamDecl::boolean("cull", true,
                           "light-space culling prepass (farthest sample depth per texel)"),
        ParamDecl::boolean("nlcull", true, "skip inserting samples that face away from the light"),
        ParamDecl::boolean("earlyout", true,
                           "stop testing a sample once it is shadowed (linked: unlinked from its "
                           "list; compact: marked)"),
        ParamDecl::enumeration(
            "conservative", Conservative::Auto,
            "conservative light-space raster: hardware (VK_EXT_conservative_rasterization), "
            "geometry (triangles expanded in a geometry shader), bbox (texel bounding box); all "
            "with an exact texel-overlap test; auto = hardware when the device has it (geometry "
            "with izb.insert=approx)",
            true)
            .when("traverse", {"auto", "raster"}),
        ParamDecl::enumeration(
            "traverse", Traverse::Auto,
            "traversal: raster (light-space conservative raster, izb.conservative) or compute "
            "(each triangle's texel box walked by compute invocations, tiles skipped by their "
            "farthest sample depth, no rasteriser); the same visibility bits; auto = raster, "
            "faster on lavapipe on 4 of 6 benchmark scenes and sizes (docs/BENCHMARKS.md); "
            "izb.work needs raster",
            true),
        ParamDecl::enumeration(
            "alpha", AlphaTest::Exact,
            "alpha-tested occluders (scenes with MASK materials only): exact (alpha at the point "
            "where each sample's shadow ray crosses the triangle, as the reference judges it) or "
            "fragment (the paper's cheap mode: one alpha lookup per light-space texel, at its "
            "centre, so holes are aliased at the grid's resolution)"),
        ParamDecl::real("epsilon", shadow::kRelativeEpsilon, 1e-7, 1e-1,
                        "self-shadow offset along the geometric normal, relative to the sample's "
                        "distance from the camera (sampling.h); the reference uses 1e-4"),
        ParamDecl::boolean(
            "work", false,
            "exact work counters of the warp model: triangles drawn, fragments that walk a list, "
            "list steps, warp-model steps at 32 lanes and at the device's subgroup, build atomics, "
            "node tests, and the pixel_warp_steps debug image (1 spp); the comparison turns it on "
            "for one extra frame per run",
            true),
        ParamDecl::boolean(
            "stats", false,
            "heavy statistics: list lengths (mean, max, histogram), traversal fragments, node "
            "tests, unlinked nodes, and the list_length / pixel_list_length debug images",
            true),
    },
    createIzb,
    {
        Out::counter("grid", "texels", "light-space grid resolution used (auto resolved)"),
        Out::counter("layers", "", "grids in use (1; cascades: izb.cascades; hot spot: 2)"),
        Out::counter("samples_inserted", "nodes",
                     "list nodes (32 spp: pixel-texel pairs asked for, the overflowing too)"),
        Out::counter("traverse_fragment_invocations", "invocations",
                     "traversal fragment-shader invocations (pipeline statistics; lavapipe "
                     "counts 4x4 blocks before the depth test; 0 for the compute traversal)"),
        Out::counter("conservative_hardware", "0 or 1", "the hardware conservative path ran"),
        Out::counter("conservative_geometry", "0 or 1", "the geometry-shader path ran"),
        Out::counter("traverse_compute", "0 or 1", "the compute traversal ran (izb.traverse)"),
        Out::counter("traverse_queue_tiles", "tiles",
                     "compute traversal: coarse tiles (32x32 texels) with more than 64 texels to "
                     "test, queued for a subgroup",
                     {"izb.traverse=compute"}),
        Out::counter("traverse_queue_spills", "tiles",
                     "compute traversal: queued tiles the full queue could not take, walked by "
                     "one lane instead (correct, slower; the next frame's queue doubles)",
                     {"izb.traverse=compute"}),
        Out::counter(
            "bytes_traverse_queue", "bytes",
            "compute traversal: the tile queue (grown to twice the tiles a frame asked for)",
            {"izb.traverse=compute"}),
        Out::counter("bytes_head", "bytes", "list heads (linked)"),
        Out::counter("bytes_next", "bytes", "next pointers or the 32 spp node pool (linked)"),
        Out::counter("bytes_offsets", "bytes", "list offsets (compact)", {"izb.layout=compact"}),
        Out::counter("bytes_nodes", "bytes", "nodes with inline origins (compact)",
                     {"izb.layout=compact"}),
        Out::counter("bytes_counts", "bytes", "samples per texel (compact)",
                     {"izb.layout=compact"}),
        Out::counter("bytes_slots", "bytes", "texel and rank per sample (compact)",
                     {"izb.layout=compact"}),
        Out::counter("bytes_max_depth", "bytes", "farthest sample depth per texel"),
        Out::counter("bytes_shadowed", "bytes", "per-pixel shadowed flags or 32 spp masks"),
        Out::counter("bytes_light_depth", "bytes", "the culling prepass's depth buffer"),
        Out::counter("hotspot_tiles", "tiles", "tiles (1/64 of the side) found hot",
                     {"izb.hotspot=2"}),
        Out::counter("hotspot_zoom", "ratio", "layer 0's texel size over layer 1's",
                     {"izb.hotspot=2"}),
        Out::counter("insertion_overflows", "pixels",
                     "32 spp: pixels left out because the node pool was full (never silent; the "
                     "next frame's pool grows to fit)",
                     {"izb.spp=32"}),
        Out::counter("pool_nodes", "nodes",
                     "32 spp: the node pool (4 per pixel, 8 with layers, or 5/4 of what the "
                     "last frame asked for)",
                     {"izb.spp=32"}),
        Out::counter("approx_insertion_fallbacks", "pixels",
                     "32 spp approximate insertion: footprints too wide, inserted exactly",
                     {"izb.spp=32", "izb.insert=approx"}),
        Out::counter("traverse_depth_passed", "fragments",
                     "traversal fragments past the early depth test", {"izb.stats=true"}),
        Out::counter("traverse_texel_rejects", "fragments",
                     "... of them discarded by the exact texel-overlap test", {"izb.stats=true"}),
        Out::counter("node_tests", "tests",
                     "samples tested against a triangle in this run (early-out: order-dependent)",
                     {"izb.stats=true"}),
        Out::counter("unlinked_nodes", "nodes", "samples unlinked (marked) once shadowed",
                     {"izb.stats=true"}),
        Out::counter("nonempty_texels", "texels", "texels with a list", {"izb.stats=true"}),
        Out::counter("max_list_length", "nodes", "the longest list", {"izb.stats=true"}),
        Out::counter("mean_list_length", "nodes", "mean over non-empty lists", {"izb.stats=true"}),
        Out::counter("lists_len_*+", "texels", "lists of 2^b nodes or more, below 2^(b+1)",
                     {"izb.stats=true"}),
        Out::counter("triangles_drawn", "triangles",
                     "triangles entering the traversal's geometry stage, per layer",
                     {"izb.work=true"}),
        Out::counter("traverse_fragments", "fragments", "fragments that reach the list walk",
                     {"izb.work=true"}),
        Out::counter("list_steps", "nodes", "walked list lengths summed (F * La)",
                     {"izb.work=true"}),
        Out::counter("simt_steps_w32", "lane steps",
                     "warp model at 32 lanes: per triangle and 8x4 tile, longest walk x fragments",
                     {"izb.work=true"}),
        Out::counter("simt_steps_wN", "lane steps", "the same over the device's own subgroups",
                     {"izb.work=true"}),
        Out::counter("subgroup_size", "lanes", "the device's fragment subgroup size",
                     {"izb.work=true"}),
        Out::counter("build_atomics", "atomics", "global atomics of the list build",
                     {"izb.work=true"}),
        Out::counter("warp_groups", "groups", "warp-model groups (triangle, tile)",
                     {"izb.work=true"}),
        Out::counter("warp_group_overflows", "fragments",
                     "fragments whose group found no slot (the frame is measured again)",
                     {"izb.work=true"}),
        Out::counter("work_incomplete", "0 or 1", "1: warp_group_overflows > 0", {"izb.work=true"}),
        Out::counter("bytes_warp_groups", "bytes", "the warp-model group table", {"izb.work=true"}),
        Out::lightImage("list_length", "nodes", "list length per light texel (layer 0)",
                        {"izb.stats=true"}),
        Out::image("pixel_list_length", "nodes",
                   "per pixel, the length of its texel's list in its layer (1 spp)",
                   {"izb.stats=true"}),
        Out::image("pixel_warp_steps", "lane steps",
                   "per pixel, its share of its warp tile's warp-model cost (1 spp)",
                   {"izb.work=true"}),
        Out::image("mask_low", "bits", "32 spp: samples 0-15 of the mask", {"izb.spp=32"}),
        Out::image("mask_high", "bits", "32 spp: samples 16-31 of the mask", {"izb.spp=32"}),
    },
    {kLayerStudy},
    checkIzb};
SHADOWLAB_REGISTER_TECHNIQUE(kIzb);

}  // namespace

}  // namespace shadowlab::izb
