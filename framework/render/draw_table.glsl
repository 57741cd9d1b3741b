// A scene's triangles by number in compute and vertex-pulling shaders (GLSL only): the draw
// table (render::DrawTable, draw_table.h) finds a triangle's draw, then its indices and its
// vertices' positions. The includer places the three buffers by defining their bindings,
// DRAW_TABLE_INDICES, DRAW_TABLE_VERTICES and DRAW_TABLE_DRAWS, before including.
#ifndef SHADOWLAB_RENDER_DRAW_TABLE_GLSL
#define SHADOWLAB_RENDER_DRAW_TABLE_GLSL

#if !defined(DRAW_TABLE_INDICES) || !defined(DRAW_TABLE_VERTICES) || !defined(DRAW_TABLE_DRAWS)
#error "define DRAW_TABLE_INDICES, DRAW_TABLE_VERTICES and DRAW_TABLE_DRAWS (bindings) first"
#endif
layout(std430, set = 0, binding = DRAW_TABLE_INDICES) readonly buffer DrawIndices {
    uint drawIndices[];
};
layout(std430, set = 0, binding = DRAW_TABLE_VERTICES) readonly buffer DrawVertices {
    float drawVertexData[];  // render::Vertex: 6 floats
};
layout(std430, set = 0, binding = DRAW_TABLE_DRAWS) readonly buffer DrawTableBlock {
    uvec4 info;     // draws, triangles, 0, 0
    uvec4 draws[];  // first index, triangles, vertex offset, first triangle
} drawTable;

// The draw holding triangle tri (draws are in triangle order): a binary search.
uvec4 drawTableDraw(uint tri) {
    uint lo = 0u, hi = drawTable.info.x;  // draws[lo].w <= tri < draws[hi].w
    while (hi - lo > 1u) {
        uint mid = (lo + hi) >> 1u;
        if (drawTable.draws[mid].w <= tri) lo = mid;
        else hi = mid;
    }
    return drawTable.draws[lo];
}

// Triangle tri's vertex numbers (the draw's vertex offset applied).
void drawTableVertices(uint tri, out uint idx[3]) {
    uvec4 d = drawTableDraw(tri);
    uint first = d.x + 3u * (tri - d.w);
    for (int i = 0; i < 3; ++i) idx[i] = uint(int(drawIndices[first + uint(i)]) + int(d.z));
}

// Vertex number i's scene-local position moved by `offset`.
vec3 drawTablePosition(uint i, vec3 offset) {
    uint o = 6u * i;
    return vec3(drawVertexData[o], drawVertexData[o + 1u], drawVertexData[o + 2u]) + offset;
}

// Triangle tri's corners, scene-local positions moved by `offset` (camera-relative with the
// frame's scene offset).
void drawTableTriangle(uint tri, vec3 offset, out vec3 v[3]) {
    uint idx[3];
    drawTableVertices(tri, idx);
    for (int i = 0; i < 3; ++i) v[i] = drawTablePosition(idx[i], offset);
}

#endif
