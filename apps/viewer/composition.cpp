#include "apps/viewer/composition.h"

#include <algorithm>

namespace shadowlab::viewer {

Composition renderPanes(ViewerState& s, int w, int h) {
    Composition c;
    const PaneSet& panes = s.panes;
    c.rects = paneRects(panes.layout, panes.split, w, h);
    const scene::Scene& scene = s.scene.setup->scene;
    const view::Camera camera = currentCamera(s.nav, scene);
    const view::Light light = currentLight(s.nav, scene);
    c.key = std::to_string(w) + "x" + std::to_string(h) +
            std::to_string(panes.layout == Layout::Two) + std::to_string(splitX(panes.split, w));
    const int div = s.ui.dragging ? 2 : 1;
    for (size_t i = 0; i < panes.all.size() && i < c.rects.size(); ++i) {
        Pane& pane = *panes.all[i];
        const uint32_t pw = uint32_t(std::max(1, c.rects[i].width / div));
        const uint32_t ph = uint32_t(std::max(1, c.rects[i].height / div));
        pane.render(render::FrameView::make(camera, light, scene.origin, pw, ph), s.ui.dragging);
        c.images.push_back(&pane.image());
        c.key += " " + std::to_string(uintptr_t(&pane)) + ":" + std::to_string(pane.imageVersion());
    }
    c.key += " " + std::to_string(int(panes.layout));
    return c;
}

}  // namespace shadowlab::viewer
