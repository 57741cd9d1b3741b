// samplesInserted, the cheap counter: one shared-memory atomic per invocation and one global
// atomic per workgroup (per-sample global atomics would serialise the build on lavapipe).
// Every invocation of the group must call it (it contains a barrier).
shared uint sInserted;

void countInserted(bool inserted) {
    if (gl_LocalInvocationIndex == 0u) sInserted = 0u;
    barrier();
    if (inserted) atomicAdd(sInserted, 1u);
    barrier();
    if (gl_LocalInvocationIndex == 0u && sInserted > 0u)
        atomicAdd(counters.samplesInserted, sInserted);
}
