#pragma once
// Heap settings for the per-particle arrays (glibc only; elsewhere these do nothing).
//
// libsuperlu_dist, loaded with PETSc, calls mallopt(M_MMAP_MAX, 0) and mallopt(M_TRIM_THRESHOLD,
// −1) in its static initializer: no block is ever mapped and the heap never shrinks, so every
// freed per-particle array (the scene copy, rebuild and set-up temporaries) stays resident (~115 B
// per particle of peak memory at 160,000 particles). Any such mallopt call also ends glibc's
// dynamic mmap threshold for the process, so the settings below are fixed ones, not "glibc's
// defaults".

namespace tfsph {

// Call first thing in main (before MPI/PETSc allocate): blocks of 128 KiB and more are mapped and
// returned to the system on free (allocator.cpp has the measurement); smaller ones come from the
// heap, whose top is trimmed beyond 128 KiB.
void configure_allocator();

// Give the free pages inside the heap back to the system (after a set-up phase whose small
// temporaries sit below later allocations).
void release_free_memory();

}  // namespace tfsph
