#pragma once
// MemoryPolicy: how the solver's memory comes from and goes back to the system (glibc).
// By default glibc serves a large block from the system (mmap) only while the block is
// larger than any it has seen freed, and keeps freed heap blocks resident for reuse. A
// time folder's write frees the neighbour list and the last good state for its VTK
// arrays, then makes them again elsewhere: measured, the write's memory then stayed
// resident, +57 bytes per particle of peak RSS from the first write on (dam break,
// 24,032 particles). With the two calls below the peak is the run's own arrays.
namespace nami {

// At the start of a solver: per-particle arrays (64 kB and more) always from the system,
// back to it when freed.
void useSystemMemoryForLargeArrays();

// After a write: the heap's free pages back to the system.
void releaseFreeMemory();

} // namespace nami
