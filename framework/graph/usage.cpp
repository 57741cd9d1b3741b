// The Usage tables: what each usage means for pass kinds, synchronisation scopes, layouts and
// creation flags (which resource type supports it is constexpr, in render_graph.h).

#include <algorithm>

#include "framework/graph/graph_internal.h"

namespace shadowlab::graph {

const char* toString(Usage usage) {
    switch (usage) {
        case Usage::Sampled:
            return "Sampled";
        case Usage::Storage:
            return "Storage";
        case Usage::ColorAttachment:
            return "ColorAttachment";
        case Usage::DepthAttachment:
            return "DepthAttachment";
        case Usage::TransferSrc:
            return "TransferSrc";
        case Usage::TransferDst:
            return "TransferDst";
        case Usage::Uniform:
            return "Uniform";
        case Usage::Vertex:
            return "Vertex";
        case Usage::Index:
            return "Index";
        case Usage::Indirect:
            return "Indirect";
    }
    return "unknown usage";
}

}  // namespace shadowlab::graph

namespace shadowlab::graph::detail {

const char* toString(PassKind kind) {
    switch (kind) {
        case PassKind::Graphics:
            return "graphics";
        case PassKind::Compute:
            return "compute";
        case PassKind::Transfer:
            return "transfer";
    }
    return "unknown";
}

bool isReadOnly(Usage usage) {
    return usage == Usage::Sampled || usage == Usage::Uniform || usage == Usage::Vertex ||
           usage == Usage::Index || usage == Usage::Indirect || usage == Usage::TransferSrc;
}

const char* kindMismatch(Usage usage, PassKind kind) {
    switch (usage) {
        case Usage::ColorAttachment:
        case Usage::DepthAttachment:
        case Usage::Vertex:
        case Usage::Index:
            return kind == PassKind::Graphics ? "" : "only a graphics pass can use it";
        case Usage::Sampled:
        case Usage::Storage:
        case Usage::Uniform:
        case Usage::Indirect:
            return kind == PassKind::Transfer ? "a transfer pass runs no shaders or draws" : "";
        case Usage::TransferSrc:
        case Usage::TransferDst:
            return "";
    }
    return "";
}

static VkPipelineStageFlags shaderStages(PassKind kind) {
    switch (kind) {
        case PassKind::Graphics:
            return VK_PIPELINE_STAGE_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_GEOMETRY_SHADER_BIT |
                   VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT;
        case PassKind::Compute:
            return VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT;
        case PassKind::Transfer:
            break;  // rejected by kindMismatch
    }
    return VK_PIPELINE_STAGE_ALL_COMMANDS_BIT;
}

AccessInfo accessFor(Usage usage, PassKind kind, bool write) {
    switch (usage) {
        case Usage::Sampled:
            return {shaderStages(kind), VK_ACCESS_SHADER_READ_BIT,
                    VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
        case Usage::Storage:
            return {shaderStages(kind),
                    VK_ACCESS_SHADER_READ_BIT |
                        (write ? VkAccessFlags{VK_ACCESS_SHADER_WRITE_BIT} : 0u),
                    VK_IMAGE_LAYOUT_GENERAL};
        case Usage::ColorAttachment:
            return {VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
                    VK_ACCESS_COLOR_ATTACHMENT_READ_BIT |
                        (write ? VkAccessFlags{VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT} : 0u),
                    VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
        case Usage::DepthAttachment:
            return {VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT |
                        VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT,
                    VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT |
                        (write ? VkAccessFlags{VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT} : 0u),
                    write ? VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL
                          : VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL};
        case Usage::TransferSrc:
            return {VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_READ_BIT,
                    VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL};
        case Usage::TransferDst:
            return {VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT,
                    VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL};
        case Usage::Uniform:
            return {shaderStages(kind), VK_ACCESS_UNIFORM_READ_BIT, VK_IMAGE_LAYOUT_UNDEFINED};
        case Usage::Vertex:
            return {VK_PIPELINE_STAGE_VERTEX_INPUT_BIT, VK_ACCESS_VERTEX_ATTRIBUTE_READ_BIT,
                    VK_IMAGE_LAYOUT_UNDEFINED};
        case Usage::Index:
            return {VK_PIPELINE_STAGE_VERTEX_INPUT_BIT, VK_ACCESS_INDEX_READ_BIT,
                    VK_IMAGE_LAYOUT_UNDEFINED};
        case Usage::Indirect:
            return {VK_PIPELINE_STAGE_DRAW_INDIRECT_BIT, VK_ACCESS_INDIRECT_COMMAND_READ_BIT,
                    VK_IMAGE_LAYOUT_UNDEFINED};
    }
    return {};
}

VkImageUsageFlags imageUsageFlag(Usage usage) {
    switch (usage) {
        case Usage::Sampled:
            return VK_IMAGE_USAGE_SAMPLED_BIT;
        case Usage::Storage:
            return VK_IMAGE_USAGE_STORAGE_BIT;
        case Usage::ColorAttachment:
            return VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
        case Usage::DepthAttachment:
            return VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;
        case Usage::TransferSrc:
            return VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
        case Usage::TransferDst:
            return VK_IMAGE_USAGE_TRANSFER_DST_BIT;
        default:
            return 0;
    }
}

VkBufferUsageFlags bufferUsageFlag(Usage usage) {
    switch (usage) {
        case Usage::Storage:
            return VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
        case Usage::TransferSrc:
            return VK_BUFFER_USAGE_TRANSFER_SRC_BIT;
        case Usage::TransferDst:
            return VK_BUFFER_USAGE_TRANSFER_DST_BIT;
        case Usage::Uniform:
            return VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT;
        case Usage::Vertex:
            return VK_BUFFER_USAGE_VERTEX_BUFFER_BIT;
        case Usage::Index:
            return VK_BUFFER_USAGE_INDEX_BUFFER_BIT;
        case Usage::Indirect:
            return VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT;
        default:
            return 0;
    }
}

VkImageLayout mergeLayouts(const std::vector<VkImageLayout>& layouts) {
    if (layouts.empty()) return VK_IMAGE_LAYOUT_UNDEFINED;
    if (layouts.size() == 1) return layouts.front();
    auto only = [&](std::initializer_list<VkImageLayout> allowed) {
        return std::all_of(layouts.begin(), layouts.end(), [&](VkImageLayout l) {
            return std::find(allowed.begin(), allowed.end(), l) != allowed.end();
        });
    };
    // A depth attachment that is also tested read-only needs only the writable layout; depth
    // testing while sampling the same image is allowed in the read-only depth layout.
    if (only({VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL,
              VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL})) {
        return VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
    }
    if (only({VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL,
              VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL})) {
        return VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL;
    }
    return VK_IMAGE_LAYOUT_GENERAL;
}

}  // namespace shadowlab::graph::detail
