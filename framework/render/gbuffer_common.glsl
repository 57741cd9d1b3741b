// Push constants of the G-buffer pass; mirrored by GBufferPush in gbuffer_pass.cpp.
layout(push_constant) uniform GBufferPush {
    mat4 viewProj;      // camera-relative world -> clip
    vec4 sceneOffset;   // xyz: scene origin - camera position
    vec4 forward;       // xyz: camera forward (unit), for linear view depth
    vec4 baseColor;     // rgb: material colour
    uint firstIndex;    // of this draw in the index buffer
    int vertexOffset;   // of this draw in the vertex buffer
} pc;
