#pragma once
// The report's videos, encoded by Debian's ffmpeg as VP9 in WebM: Chromium and Firefox play
// them from file:// with nothing else installed, so a report with videos still opens offline.
// Frames are collected as 8-bit RGB on the host (a sequence is timed first, encoded after: an
// encoder running beside the timed frames would share the CPU device's cores).

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "framework/metrics/image.h"

namespace shadowlab::compare {

// Frames of one size, 8-bit RGB, in order.
class VideoFrames {
  public:
    VideoFrames(uint32_t width, uint32_t height, double fps);

    // Appends `image` (1 channel: grey; 3 or 4: RGB, alpha dropped), 0..1 display-encoded,
    // quantised as metrics::writePng8 does. Throws std::invalid_argument for another size.
    void add(const metrics::ImageF& image);

    uint32_t width() const { return m_width; }
    uint32_t height() const { return m_height; }
    double fps() const { return m_fps; }
    size_t count() const { return m_rgb.size() / (size_t(m_width) * m_height * 3); }
    const std::vector<uint8_t>& rgb() const { return m_rgb; }

  private:
    uint32_t m_width, m_height;
    double m_fps;
    std::vector<uint8_t> m_rgb;
};

// One cell of a grid video: a video made by Ffmpeg::encode and the label drawn over it.
struct GridTile {
    std::filesystem::path video;
    std::string label;
};

class Ffmpeg {
  public:
    // Finds ffmpeg on PATH and a font for the labels (fontconfig's "sans", else DejaVu Sans);
    // throws std::runtime_error with one sentence naming the package when either is missing.
    Ffmpeg();

    // Whether the constructor would succeed.
    static bool available();

    // Writes `frames` (at least one) to `out` (.webm) atomically. Frames up to kDoubleBelow
    // pixels wide are doubled with nearest-neighbour scaling: VP9 in WebM is 4:2:0, one colour
    // sample per 2x2 pixels, so a one-pixel error would otherwise lose its colour.
    void encode(const VideoFrames& frames, const std::filesystem::path& out) const;

    // Writes a grid of `tiles` (videos of one frame count; at least one) to `out` atomically:
    // `columns` per row, each scaled to the first tile's size made at most `maxWidth` / columns
    // wide, its label in a box at the top left.
    void grid(const std::vector<GridTile>& tiles, uint32_t columns, uint32_t maxWidth,
              const std::filesystem::path& out) const;

    static constexpr uint32_t kDoubleBelow = 960;

  private:
    std::filesystem::path m_executable, m_font;
};

// The label text for a drawtext filter's textfile: one line, at most 60 characters.
std::string tileLabel(std::string text);

}  // namespace shadowlab::compare
