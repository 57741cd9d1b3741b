#include "apps/viewer/flicker_window.h"

#include <vector>

#include "framework/metrics/temporal.h"

namespace shadowlab::viewer {

void FlickerWindow::restart() {
    m_lastTechnique = {};
    m_lastReference = {};
    m_pairs.clear();
    m_map = {};
}

void FlickerWindow::add(const metrics::ImageF& technique, const metrics::ImageF& reference) {
    if (!m_lastTechnique.empty() &&
        (technique.width != m_lastTechnique.width || technique.height != m_lastTechnique.height))
        restart();
    const bool first = m_lastTechnique.empty();
    const std::vector<metrics::ImageF> t =
        first ? std::vector{technique} : std::vector{m_lastTechnique, technique};
    const std::vector<metrics::ImageF> r =
        first ? std::vector{reference} : std::vector{m_lastReference, reference};
    // Checked there (channels, sizes), the first frame too, before the window changes.
    metrics::ImageF pair = metrics::excessFlickerMap(t, r);
    m_lastTechnique = technique;
    m_lastReference = reference;
    if (!first) m_pairs.push_back(std::move(pair));
    while (m_pairs.size() > kFlickerFrames - 1) m_pairs.pop_front();
    // Summed anew rather than kept as a running sum: adding and later subtracting a pair would
    // leave rounding residue where the window's true sum is 0.
    m_map = metrics::ImageF(technique.width, technique.height, 1, 0.0f);
    for (const metrics::ImageF& p : m_pairs)
        for (size_t i = 0; i < p.data.size(); ++i) m_map.data[i] += p.data[i];
}

double FlickerWindow::flickeringShare(const metrics::PixelMask* valid) const {
    size_t included = 0, flickering = 0;
    for (size_t i = 0; i < m_map.data.size(); ++i) {
        if (valid && (i >= valid->size() || !(*valid)[i])) continue;
        ++included;
        flickering += m_map.data[i] > metrics::kWrongThreshold ? 1 : 0;
    }
    return included ? double(flickering) / double(included) : 0.0;
}

}  // namespace shadowlab::viewer
