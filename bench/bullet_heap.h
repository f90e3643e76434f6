// Counts the heap Bullet allocates: every Bullet allocation (bodies, shapes, broadphase
// nodes, contact manifolds and pools, the solver's arrays) goes through btAlignedAlloc, whose
// functions can be replaced process-wide. Install before the first Bullet object exists.
#pragma once

#include <cstddef>

namespace packsim::bench {

void count_bullet_heap();  // replaces Bullet's allocation functions with counting ones

struct BulletHeap {
  std::size_t live_bytes = 0, peak_bytes = 0, allocations = 0;
};
BulletHeap bullet_heap();  // bytes requested by Bullet (plus 16 bytes of bookkeeping each)

}  // namespace packsim::bench
