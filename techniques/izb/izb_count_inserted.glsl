// samplesInserted, the cheap counter: one shared-memory atomic per invocation and one global
// atomic per workgroup (per-sample global atomics would serialise the build on lavapipe).
// Every invocation of the group must call it (it contains a barrier).
shared uint sInserted;

void countInserted(uint nodes) {
    if (gl_LocalInvocationIndex == 0u) sInserted = 0u;
    barrier();
    if (nodes > 0u) atomicAdd(sInserted, nodes);
    barrier();
    if (gl_LocalInvocationIndex == 0u && sInserted > 0u)
        atomicAdd(counters.samplesInserted, sInserted);
}
