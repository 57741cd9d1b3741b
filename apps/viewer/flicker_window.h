#pragma once
// The "flicker" view's accumulation: the per-pixel excess flicker (metrics::excessFlickerMap,
// |dv_technique - dv_reference| summed over consecutive frames) of a pane's last kFlickerFrames
// frames, each frame judged against the same-samples reference of that same frame. The map
// adds up over pairs, so the window keeps one map per pair and the previous frame's two images:
// a new frame costs one pair and one sum. No GPU here: the pane traces and feeds the frames.

#include <cstddef>
#include <deque>

#include "framework/metrics/image.h"
#include "framework/metrics/visibility_error.h"

namespace shadowlab::viewer {

// Half a second at 30 fps: long enough for a sun turning a few degrees a second to sweep a
// shadow edge across several texels of a coarse map (its shimmer shows), short enough that the
// map follows a moving view. Memory: one 1-channel float map per pair (8 MB each at 1080p).
inline constexpr size_t kFlickerFrames = 16;
// The heat map's top, in visibility units summed over the window: two shadow edges crossing a
// pixel a frame early or late (each costs 1 + 1), or four flips the reference does not make.
// One mistimed edge (2) is mid-ramp; one frame's 1/64 disagreement is barely above black.
inline constexpr float kFlickerSaturation = 4.0f;

class FlickerWindow {
  public:
    void restart();
    // The next frame: the technique's visibility and its reference (1 channel, one size; else
    // std::invalid_argument from metrics). A frame of another size than the window's restarts
    // it first. Past kFlickerFrames frames, the oldest pair leaves the window.
    void add(const metrics::ImageF& technique, const metrics::ImageF& reference);
    size_t frames() const { return m_lastTechnique.empty() ? 0 : m_pairs.size() + 1; }
    // The sum over the window's pairs, 1 channel of the frames' size (zeros after one frame);
    // empty before the first frame.
    const metrics::ImageF& map() const { return m_map; }
    // The share of pixels (those of `valid`, all without it) whose map value is above
    // metrics::kWrongThreshold, as metrics::ExcessFlicker::flickering counts them.
    double flickeringShare(const metrics::PixelMask* valid = nullptr) const;

  private:
    metrics::ImageF m_lastTechnique, m_lastReference;
    std::deque<metrics::ImageF> m_pairs;  // oldest first, at most kFlickerFrames - 1
    metrics::ImageF m_map;
};

}  // namespace shadowlab::viewer
