// samplesInserted, the cheap counter: a subgroup sum and one global atomic per subgroup
// (per-sample global atomics would serialise the build on lavapipe, and a workgroup's
// shared-memory sum needs two barriers).
// With IZB_FLAG_WORK the subgroup also adds up the global atomics its invocations issued
// (`atomics`) and adds them, with its samplesInserted atomic, to buildAtomics.
// Every invocation of the subgroup must call it (subgroup operations), in uniform control flow.
#extension GL_KHR_shader_subgroup_arithmetic : require
#extension GL_KHR_shader_subgroup_basic : require

void countInserted(uint nodes, uint atomics) {
    bool work = (pc.size.w & IZB_FLAG_WORK) != 0u;
    uint inserted = subgroupAdd(nodes);
    uint issued = work ? subgroupAdd(atomics) : 0u;
    if (!subgroupElect()) return;
    if (inserted > 0u) atomicAdd(counters.samplesInserted, inserted);
    // + 1: the samplesInserted atomic (this instrumentation's own atomic is not counted).
    if (work && (issued > 0u || inserted > 0u))
        atomicAdd(counters.buildAtomics, issued + (inserted > 0u ? 1u : 0u));
}
