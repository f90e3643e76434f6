#include "bullet_heap.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <new>

#include <LinearMath/btAlignedAllocator.h>

namespace packsim::bench {

namespace {

// Bullet's solver runs on one thread (Debian builds it without BT_THREADSAFE), so plain
// counters suffice.
BulletHeap heap;

// Each block is preceded by a header holding the block's base pointer and size; the header
// is a whole multiple of the alignment, so the block stays aligned.
std::size_t header_bytes(int alignment) { return std::max<std::size_t>(16, std::size_t(alignment)); }

void* counting_alloc(std::size_t size, int alignment) {
  const std::size_t header = header_bytes(alignment);
  void* base = nullptr;
  if (posix_memalign(&base, std::max<std::size_t>(16, std::size_t(alignment)), header + size) != 0) return nullptr;
  char* block = static_cast<char*>(base) + header;
  reinterpret_cast<void**>(block)[-2] = base;
  reinterpret_cast<std::size_t*>(block)[-1] = header + size;
  heap.live_bytes += header + size;
  heap.peak_bytes = std::max(heap.peak_bytes, heap.live_bytes);
  heap.allocations += 1;
  return block;
}

void counting_free(void* p) {
  if (!p) return;
  char* block = static_cast<char*>(p);
  heap.live_bytes -= reinterpret_cast<std::size_t*>(block)[-1];
  std::free(reinterpret_cast<void**>(block)[-2]);
}

}  // namespace

void count_bullet_heap() { btAlignedAllocSetCustomAligned(&counting_alloc, &counting_free); }

BulletHeap bullet_heap() { return heap; }

}  // namespace packsim::bench
