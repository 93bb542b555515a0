#pragma once
// The process keeps the heap memory it frees (glibc): no allocation is served by mmap and the
// heap is never trimmed. A PFEM step frees and reallocates its largest arrays at every remesh
// (CHOLMOD's supernodal factor, about 100 MB at 1e5 nodes; the sparse patterns; the element
// lists). Served by mmap, each comes back as fresh pages that fault in one by one and are zeroed
// by the kernel before CHOLMOD zeroes them again. Process-wide: a program that runs PFEM calls it
// once before its first step (run_pfem, pfem_bench). Measured in benchmarks/pfem_speed/README.md.
namespace tf::pfem {

void keep_freed_heap_memory();

}  // namespace tf::pfem
