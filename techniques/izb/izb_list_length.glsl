// The length of one light texel's list, for the statistics and the duality view. The including
// shader declares `head` (linked: heads; compact: grid^2 + 1 offsets) and `next` (linked: the
// nodes; compact: the offsets again).
uint listLengthOf(uint texel) {
    if ((pc.size.w & IZB_FLAG_COMPACT) != 0u) return head[texel + 1u] - head[texel];
    // Bounded by the pixel count: a list holds a pixel at most once (32 spp: one node per pixel
    // and texel).
    uint length = 0u;
    uint cur = head[texel];
    uint limit = pc.size.y * pc.size.z;
    while (cur != IZB_EMPTY && length < limit) {
        ++length;
        // 32 spp nodes are {pixel, next} pairs.
        cur = (pc.size.w & IZB_FLAG_SPP32) != 0u ? next[2u * (cur - 1u) + 1u] : next[cur - 1u];
    }
    return length;
}
