#include "apps/viewer/reference_job.h"

#include <cstring>

#include "techniques/reference/parallel_rows.h"
#include "techniques/reference/reference_tracer.h"

namespace shadowlab::viewer {

void ReferenceJob::start(const scene::Scene& scene, const shadow::HostGBuffer& gbuffer,
                         const render::FrameView& view, int spp) {
    cancel();
    m_cancel = false;
    m_finished = false;
    m_rows = 0;
    m_error.clear();
    m_result = {};
    m_totalRows = std::max(1u, view.height);
    // The tracer's G-buffer, copied here: the worker must not share the pane's buffers.
    reference::HostGBuffer g;
    g.width = gbuffer.position.width;
    g.height = gbuffer.position.height;
    g.position.resize(gbuffer.position.pixelCount());
    g.geoNormal.resize(gbuffer.geoNormal.pixelCount());
    std::memcpy(g.position.data(), gbuffer.position.data.data(),
                g.position.size() * sizeof(glm::vec4));
    std::memcpy(g.geoNormal.data(), gbuffer.geoNormal.data.data(),
                g.geoNormal.size() * sizeof(glm::vec3));
    if (m_scenePtr != &scene) {
        m_embree.reset();
        m_scenePtr = &scene;
    }
    m_thread = std::thread([this, &scene, g = std::move(g), view, spp] {
        try {
            if (!m_embree) m_embree = std::make_shared<reference::EmbreeScene>(scene);
            reference::TraceOptions options;
            options.rowsDone = &m_rows;
            options.cancel = &m_cancel;
            m_result = reference::traceSameSamples(*m_embree, g, view, spp, options).visibility;
        } catch (const reference::TraceCancelled&) {
            m_result = {};
        } catch (const std::exception& e) {
            m_error = e.what();
            m_result = {};
        }
        m_finished = true;
    });
}

void ReferenceJob::cancel() {
    if (!m_thread.joinable()) return;
    m_cancel = true;
    m_thread.join();
    m_result = {};
}

float ReferenceJob::progress() const {
    return std::min(1.0f, float(m_rows.load()) / float(m_totalRows));
}

std::optional<metrics::ImageF> ReferenceJob::take() {
    if (!m_thread.joinable() || !m_finished.load()) return std::nullopt;
    m_thread.join();
    if (m_result.empty()) return std::nullopt;
    return std::move(m_result);
}

}  // namespace shadowlab::viewer
