#pragma once
// Large messages (a wall mesh of 1e4 nodes is 0.5 MB) are above glibc's mmap threshold, so
// every buffer would be mapped fresh and page-faulted in on each exchange: measured 2.2 ms per
// 1e4-node Advance round trip over ipc, against 0.8 ms with large blocks kept in the heap
// (docs/performance.md). Each process calls this once at start-up.
namespace hydrofrac::protocol {

void keep_large_buffers_in_heap();

}  // namespace hydrofrac::protocol
