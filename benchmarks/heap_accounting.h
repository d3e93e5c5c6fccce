#pragma once
// Heap accounting through the global allocator, for the benchmarks' peak-memory figures:
// heap_in_use and heap_peak in bytes. Include in exactly one file of a program (it replaces
// the global operator new and delete).
#include <malloc.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<size_t> heap_in_use{0};
std::atomic<size_t> heap_peak{0};
void* counted(void* p) {
  const size_t now = heap_in_use += malloc_usable_size(p);
  size_t peak = heap_peak.load();
  while (now > peak && !heap_peak.compare_exchange_weak(peak, now)) {}
  return p;
}
void* counted_allocation(size_t size) {
  void* p = std::malloc(size ? size : 1);
  if (!p) throw std::bad_alloc();
  return counted(p);
}
void* counted_aligned_allocation(size_t size, std::align_val_t alignment) {
  void* p = nullptr;
  if (posix_memalign(&p, std::max(sizeof(void*), static_cast<size_t>(alignment)), size ? size : 1) != 0)
    throw std::bad_alloc();
  return counted(p);
}
void counted_release(void* p) {
  if (!p) return;
  heap_in_use -= malloc_usable_size(p);
  std::free(p);
}
}  // namespace
void* operator new(size_t size) { return counted_allocation(size); }
void* operator new[](size_t size) { return counted_allocation(size); }
void operator delete(void* p) noexcept { counted_release(p); }
void operator delete[](void* p) noexcept { counted_release(p); }
void operator delete(void* p, size_t) noexcept { counted_release(p); }
void operator delete[](void* p, size_t) noexcept { counted_release(p); }
// Over-aligned types (the decimation's cache-line-sized records) come through these.
void* operator new(size_t size, std::align_val_t a) { return counted_aligned_allocation(size, a); }
void* operator new[](size_t size, std::align_val_t a) { return counted_aligned_allocation(size, a); }
void operator delete(void* p, std::align_val_t) noexcept { counted_release(p); }
void operator delete[](void* p, std::align_val_t) noexcept { counted_release(p); }
void operator delete(void* p, size_t, std::align_val_t) noexcept { counted_release(p); }
void operator delete[](void* p, size_t, std::align_val_t) noexcept { counted_release(p); }

