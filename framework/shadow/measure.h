#pragma once
// Timing protocol shared by `shadowlab render`, `shadowlab bench` and the comparison reports:
// warm-up frames first (pipelines, caches, first-touch allocations), then N timed frames;
// every pass's GPU time is the median over the timed frames, and only the last frame reads
// images back (readbacks are not frame cost and are left out of the times).

#include "framework/shadow/frame_runner.h"

namespace shadowlab::shadow {

struct MeasuredPass {
    std::string name;
    double medianMs = 0.0, minMs = 0.0, maxMs = 0.0;
    bool technique = false;
};

struct Measurement {
    std::vector<MeasuredPass> passes;  // in execution order
    double totalMs = 0.0;              // sum of the pass medians
    double techniqueMs = 0.0;          // ... of the technique's passes
    // Per timed frame: the technique's passes summed, and every pass summed (their spread is
    // the frame-to-frame noise a report shows as min..max).
    std::vector<double> techniqueFrameMs, frameMs;
    FrameResult last;  // the last timed frame (counters, images asked for)
};

double median(std::vector<double> values);
// The percentile p in [0, 100] of `values` (linear between order statistics); 0 when empty.
// The sequences' time statistics (apps/compare) and the viewer's timing history use it.
double percentile(std::vector<double> values, double p);

// frames >= 1, warmup >= 0.
Measurement measureFrames(FrameRunner& runner, const render::FrameView& view,
                          ShadowTechnique* technique, int warmup, int frames,
                          const FrameOutputs& lastFrameOutputs);

// A technique that declares the boolean parameter `work` has exact work counters that cost
// time of their own (izb.work): the timed frames run without them, and this runs untimed
// frames of a second instance with work = true (params as given otherwise) and returns that
// instance's counters. A frame whose counters say `work_incomplete` > 0 (a table that had to
// grow) is run again, at most 4 frames. Empty when the technique declares no `work` or
// params already has it on (the timed frames then carry the counters).
std::map<std::string, double> measureWorkCounters(gpu::Device& device, FrameRunner& runner,
                                                  const render::FrameView& view,
                                                  const std::string& technique, ParamSet params);

}  // namespace shadowlab::shadow
