// Push constants of the G-buffer pass; mirrored by GBufferPush in gbuffer_pass.cpp.
#include "framework/render/render_interface.h"
layout(push_constant) uniform GBufferPush {
    GBUFFER_PUSH_MEMBERS
} pc;
