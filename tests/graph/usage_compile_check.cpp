// Compiled, never linked, by the graph_usage_compile_check_* tests (CMakeLists.txt here): the
// usage UsageFor rejects at compile time. CASE 0 uses every kind of usage correctly and must
// compile (so that a failure of the others is not a broken include); every other case must fail
// with UsageFor's diagnostic, which names detail::usageIsForTheOtherResourceType.

#include "framework/graph/render_graph.h"

namespace shadowlab::graph {

void declareUses(PassBuilder& b, ImageHandle image, BufferHandle buffer, Usage runtime) {
#if CASE == 0
    b.read(image, Usage::Sampled);
    b.read(buffer, Usage::Uniform);
    (void)b.write(image, Usage::ColorAttachment, Contents::Discard);
    (void)b.write(buffer, Usage::Storage);
    b.read(image, Usage::TransferSrc);
    b.read(buffer, Usage::TransferSrc);
    // A run-time usage compiles through dynamic(); the graph checks it when the pass is added.
    b.read(buffer, BufferUsage::dynamic(runtime));
    b.read(image, ImageUsage::dynamic(runtime));
#elif CASE == 1
    b.read(buffer, Usage::Sampled);
#elif CASE == 2
    (void)b.write(buffer, Usage::ColorAttachment, Contents::Discard);
#elif CASE == 3
    (void)b.write(buffer, Usage::DepthAttachment);
#elif CASE == 4
    b.read(image, Usage::Uniform);
#elif CASE == 5
    b.read(image, Usage::Vertex);
#elif CASE == 6
    b.read(image, Usage::Index);
#elif CASE == 7
    b.read(image, Usage::Indirect);
#else
#error "unknown CASE"
#endif
    (void)runtime;
}

}  // namespace shadowlab::graph
