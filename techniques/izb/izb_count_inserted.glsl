// samplesInserted, the cheap counter: one shared-memory atomic per invocation and one global
// atomic per workgroup (per-sample global atomics would serialise the build on lavapipe).
// With IZB_FLAG_WORK the group also adds up the global atomics its invocations issued
// (`atomics`) and adds them, with the group's samplesInserted atomic, to buildAtomics.
// Every invocation of the group must call it (it contains barriers).
shared uint sInserted;
shared uint sAtomics;

void countInserted(uint nodes, uint atomics) {
    bool work = (pc.size.w & IZB_FLAG_WORK) != 0u;
    if (gl_LocalInvocationIndex == 0u) {
        sInserted = 0u;
        sAtomics = 0u;
    }
    barrier();
    if (nodes > 0u) atomicAdd(sInserted, nodes);
    if (work && atomics > 0u) atomicAdd(sAtomics, atomics);
    barrier();
    if (gl_LocalInvocationIndex == 0u && sInserted > 0u)
        atomicAdd(counters.samplesInserted, sInserted);
    // + 1: the samplesInserted atomic (this instrumentation's own atomic is not counted).
    if (work && gl_LocalInvocationIndex == 0u && (sAtomics > 0u || sInserted > 0u))
        atomicAdd(counters.buildAtomics, sAtomics + (sInserted > 0u ? 1u : 0u));
}
