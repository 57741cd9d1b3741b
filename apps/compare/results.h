#pragma once
// The comparison report's data: `results.json` in a report directory, written by the runner
// (compare_runner.h) as runs finish and read by the report writer (report.h). Everything the
// HTML, the CSV and the plots show comes from this document, so a merged or resumed report is
// made exactly like a fresh one.
//
// results.json:
// {
//   "format": "shadowlab-compare-1",
//   "header": { "device", "driver", "build", "date" (ISO 8601 UTC, when the run began),
//               "command" (the exact command line), "sweep" (sweep file or "built-in"),
//               "sweep_hash" (16 hex digits: the expanded sweep; shards and resumes must agree),
//               "frames", "warmup", "truth_rays", "shard" ("K/N", only in a shard's directory),
//               "merged_from": [{"dir", "device", "driver", "date"}] (merged reports only; the
//               header's device then names every shard's device, "A; B", when they differ) },
//   "total": runs in the whole sweep, "done": runs present below, "failed": failed runs,
//   "complete": true when every run of the sweep (or of the shard) is present,
//   "views": [ {                         one per scene file x image size, in sweep order
//       "id": "v0", "scene": scene name, "view": the scene file's stem ("default" built in),
//       "scene_path", "triangles", "width", "height",
//       "reference_ms": {"same": ms, "same32": ms (only if a 32 spp run needed it), "truth": ms}
//                       (Embree on the CPU, 0 when the disk cache had it),
//       "error": one sentence, only when the view could not be opened (its runs failed too),
//       "sequence": {"frames", "fps", "sun_degrees_per_second"}, only on a view in motion
//                   (the sweep's "sequence"); its still metrics are frame 0's,
//       "images": {"lit": "images/v0_lit.png" (shaded with the truth's visibility),
//                  "truth": "images/v0_truth.png" (the truth's visibility)},
//       "videos": {"truth": WebM of the truth's lit frames}, only on a view in motion,
//       "duality": [ {                   only when an IZB run has `pixel_list_length` and
//           "list_run": run id,          another run of the view has `texel_density`
//           "density_run": run id,
//           "correlation": Pearson r over the lit-side pixels both images cover,
//           "pixels": pixels used,
//           "max_list_length", "max_density",
//           "bins": [ {"density": bin centre, "mean_list_length", "pixels"} ],
//           "list_histogram", "density_histogram": [ {"from": 2^b, "pixels"} ] } ] } ],
//   "runs": [ {                          in sweep order; absent until measured
//       "id": "r0003-1a2b3c4d" (index and a hash of the run's inputs), "index": 3,
//       "view": "v0", "configuration": the sweep entry's name, "technique",
//       "label": "shadowmap resolution=1024" (configuration plus swept values),
//       "params": {name: value} (every parameter, defaults included, as strings),
//       "swept": {name: value} (the values this run's sweep entry varies, as strings),
//       "duality_with": run id (only when the sweep pairs this run with a density run),
//       "failed": bool, "error": one sentence (failed runs only),
//       -- the rest only when not failed --
//       "samples_per_pixel": 1 or 32,
//       "timing": {"technique_ms" (median over the timed frames of the technique's GPU time),
//                  "technique_min_ms", "technique_max_ms", "frame_ms" (median whole frame),
//                  "passes": [{"name", "median_ms", "min_ms", "max_ms"}] (technique's passes,
//                  in execution order)},
//       "error_same": against the Embree reference on the same samples,
//       "error_truth": against the supersampled truth (its primary rays antialias the
//                  geometry too, which no shadow technique can match at 1 spp),
//       "error_shadow": against the shadow-only truth, the same-samples reference at 32 spp
//                  averaged per pixel; all three as metrics::toJson(VisibilityError):
//                  {"all"|"edge"|"interior": {"mae", "rmse", "max", "wrong_fraction",
//                   "false_lit_fraction", "false_shadowed_fraction", "pixels", "wrong_pixels"}},
//       "flip": LDR-FLIP (metrics/flip.h, 67 pixels per degree) of the lit image against the
//                  truth's lit image: {"all"|"edge"|"interior": {"mean", "pixels"}}, split by
//                  the truth's edge mask, background pixels left out,
//       "debug": true for an instrumentation run (the sweep configuration's "debug", by
//                  default on when its <technique>.stats parameter is): timed with its debug
//                  output on, so kept off the Pareto fronts; absent otherwise,
//       "error_sequence": on a view with a "sequence" only (sequence_runner.h): the run
//                  played over every frame by one instance, each frame timed once and judged
//                  against its own same-samples reference and truth: {"frames", "fps",
//                  "time_ms": {"median", "p95", "p99", "max", "cv", "per_frame"},
//                  "error_same": {"mean_wrong_fraction", "worst_wrong_fraction",
//                  "worst_frame", "per_frame"}, "error_truth": {"mean_mae", "worst_mae",
//                  "worst_frame", "per_frame"}, "flicker": {"excess", "edge", "interior",
//                  "flickering"} (metrics::ExcessFlicker over the pixels with geometry in every
//                  frame), "counters": {name: per_frame} (the counters that change between
//                  frames), "time_drivers": {name: correlation with the frame time}}. The
//                  report shows its metrics (metrics_decl.h) only when some run has them,
//       "counters": {name: number} (the IZB's work counters, when it has them:
//                  "triangles_drawn", "traverse_fragments", "list_steps", "simt_steps_w32",
//                  "simt_steps_wN" at "subgroup_size" N, "samples_inserted", "node_tests",
//                  "build_atomics"), "memory_bytes",
//       "images": {"lit", "visibility", "error" (signed error against the truth: red = too
//                  bright, blue = too dark), "inset_lit", "inset_visibility", "inset_error"
//                  (the inset window, enlarged), "debug_<name>" (each debug image, scaled),
//                  "flicker" (on a sequence: run_images.h's heatMap of the per-pixel excess
//                  flicker), "flip" (the FLIP map, heat map saturating at 1)} paths relative
//                  to the report directory,
//       "videos": on a sequence, {"lit", "error"}: WebM files (video.h) of every frame,
//                  lit and signed error against the frame's truth,
//       "inset": {"x", "y", "size"} (the window of the worst edge error, full-image pixels) } ],
//   "cost_model": [ {                    only when a technique's runs have the work counters
//       "technique",                     (cost_model.h): one entry per such technique, in the
//                                        order of its first run
//       "device": the header's device (the coefficients hold for it only),
//       "features": ["triangles_drawn", "traverse_fragments", "simt_steps_wN",
//                    "samples_inserted"] (counters of the run; runs lacking one are left out),
//       "subgroup_size": N of simt_steps_wN (only when every run used agrees),
//       "fits": [ {                      first the technique's time (timing.technique_ms),
//                                        then each pass of timing.passes (median_ms) in
//                                        execution order, over the runs that have that pass
//           "pass": "technique" or the pass name,
//           "coefficients": {feature: ms per unit} (>= 0; {} when not fitted),
//           "r2": 1 - SS_res / SS_tot about the mean (null when undefined or not fitted),
//           "runs": samples used,
//           "status": "" when fitted, else one sentence why not (too few runs, a merge of
//                     shards measured on different devices) } ] } ]
//   The model is time = sum of coefficient * feature with no intercept, fitted by
//   non-negative least squares over the non-failed runs of the document (every view).
// }

#include <string>

#include <nlohmann/json.hpp>

namespace shadowlab::compare {

inline constexpr const char* kResultsFormat = "shadowlab-compare-1";

// The document with every measured number that varies between identical runs removed (the
// "timing" objects, reference times, the cost model fitted to the times and the header's date
// and command): what a resumed, a
// sharded and a fresh run of one sweep must agree on exactly.
nlohmann::json withoutTimings(nlohmann::json results);

}  // namespace shadowlab::compare
