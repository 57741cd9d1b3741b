#include "apps/viewer/layout.h"

#include <algorithm>
#include <cmath>

namespace shadowlab::viewer {

int splitX(float split, int width) {
    const int area = std::max(1, width - kPanelWidth);
    return int(std::lround(std::clamp(split, 0.05f, 0.95f) * float(area)));
}

std::vector<Rect> paneRects(Layout layout, float split, int width, int height) {
    const int area = std::max(1, width - kPanelWidth);
    const int h = std::max(1, height);
    switch (layout) {
        case Layout::One:
            return {{0, 0, area, h}};
        case Layout::Two: {
            const int s = splitX(split, width);
            return {{0, 0, std::max(1, s - 1), h}, {s + 1, 0, std::max(1, area - s - 1), h}};
        }
        case Layout::Grid: {
            const int hw = area / 2, hh = h / 2;
            return {{0, 0, std::max(1, hw - 1), std::max(1, hh - 1)},
                    {hw + 1, 0, std::max(1, area - hw - 1), std::max(1, hh - 1)},
                    {0, hh + 1, std::max(1, hw - 1), std::max(1, h - hh - 1)},
                    {hw + 1, hh + 1, std::max(1, area - hw - 1), std::max(1, h - hh - 1)}};
        }
    }
    return {};
}

std::vector<uint8_t> compose(const std::vector<const metrics::ImageF*>& images,
                             const std::vector<Rect>& rects, int width, int height, bool bgra) {
    std::vector<uint8_t> out(size_t(width) * height * 4, 0);
    for (size_t i = 0; i < out.size(); i += 4) {  // the lines between panes show through
        out[i] = out[i + 1] = out[i + 2] = 200;
        out[i + 3] = 255;
    }
    const auto byte = [](float v) { return uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255)); };
    for (size_t p = 0; p < rects.size() && p < images.size(); ++p) {
        const Rect& r = rects[p];
        const metrics::ImageF* im = images[p];
        for (int y = std::max(0, r.y); y < std::min(height, r.y + r.height); ++y) {
            for (int x = std::max(0, r.x); x < std::min(width, r.x + r.width); ++x) {
                uint8_t* o = &out[(size_t(y) * width + x) * 4];
                if (!im || im->empty()) {
                    o[0] = o[1] = o[2] = 38;
                    continue;
                }
                // The pane may have rendered at a reduced size (while dragging): nearest.
                const uint32_t sx =
                    std::min(im->width - 1, uint32_t((x - r.x) * int64_t(im->width) / r.width));
                const uint32_t sy =
                    std::min(im->height - 1, uint32_t((y - r.y) * int64_t(im->height) / r.height));
                const float* s = &im->data[(size_t(sy) * im->width + sx) * im->channels];
                const uint8_t rgb[3] = {byte(s[0]), byte(s[std::min(1u, im->channels - 1)]),
                                        byte(s[std::min(2u, im->channels - 1)])};
                o[0] = bgra ? rgb[2] : rgb[0];
                o[1] = rgb[1];
                o[2] = bgra ? rgb[0] : rgb[2];
            }
        }
    }
    // The control panel's area stays dark until ImGui draws over it.
    for (int y = 0; y < height; ++y)
        for (int x = std::max(0, width - kPanelWidth); x < width; ++x) {
            uint8_t* o = &out[(size_t(y) * width + x) * 4];
            o[0] = o[1] = o[2] = 25;
        }
    return out;
}

}  // namespace shadowlab::viewer
