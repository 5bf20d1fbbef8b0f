// ProcessHeap: the malloc policy of tqmesh, a program that runs the pipeline once and exits.
//
// The stages allocate and free buffers of tens to hundreds of megabytes (harmonic fields, solver
// workspaces, patch layouts, the smoothing's arrays). In a fresh process glibc maps each of those
// afresh and unmaps it at free, so every new one is faulted in 4 KB at a time: the 288K-vertex case
// took 400K page faults and 3.5 s of system time. configureProcessHeap() makes malloc serve
// everything from the heap (no mmap of large blocks), never give memory back (so freed blocks are
// reused as they are), and grows the heap ahead by `reserve` bytes marked for transparent huge
// pages (madvise), so that first touches fault 2 MB at a time and the TLB covers more. The results
// are the same (the allocator changes no value). Measured in tqmesh, medians of 5 runs interleaved:
// fandisk 0.68 -> 0.57 s, rocker-arm-sharp40 1.72 -> 1.58 s, armadillo with 80 sites 3.37 -> 3.00
// s; the 288K case 42.6 and 38.5 -> 38.1 and 30.2 s (two pairs).
//
// Cost: the process keeps its peak memory until it exits, plus up to a huge page per region it
// touches (armadillo: 163 -> 172 MB peak). Not for a library: in a long-lived process (ParaView,
// the benchmarks' repeated runs) glibc's adaptive mmap threshold already reuses the blocks, and
// the policy there measured from 6 % faster to 7 % slower, so the VTK module never calls this.
#ifndef tqmesh_ProcessHeap_h
#define tqmesh_ProcessHeap_h

#include <cstddef>

namespace tqmesh
{

/// The heap grown ahead by default: half the machine's memory, from 1 GiB to the largest top pad
/// malloc takes (an int: 2 GiB less a byte), virtual memory until touched. Only the reserve is
/// marked for huge pages, and growth past it is not: fertility Loop-subdivided 3 times with its 24
/// sites peaked at 2.3 GB in stage 2, where a reserve of 1 GiB left 304K page faults and one of 2
/// GiB 58K. The time it saves is within these machines' noise (stage 2 alone, two pairs of runs:
/// system time 6.3 and 3.9 -> 4.1 and 2.8 s; the whole pipeline, two pairs: 48.7 -> 44.9 s, 42.3
/// -> 44.3 s): zeroing the fresh pages costs more than faulting them.
std::size_t defaultHeapReserve();

/// Applies the policy above; call once, first thing in main(). False (and nothing changed beyond
/// what succeeded) where the C library or the kernel does not offer it; the program runs as before.
/// @param[in] reserve  bytes of heap to grow ahead and mark for huge pages (virtual memory only
///   until touched)
bool configureProcessHeap(std::size_t reserve = defaultHeapReserve());

} // namespace tqmesh

#endif
