// Heap-use counting for the no-allocation tests; see alloc_counter.hpp.
#include "alloc_counter.hpp"

#include <atomic>
#include <cstddef>
#include <new>

// The real allocator, reached through the linker's --wrap (only this executable is linked so).
extern "C" {
void* __real_malloc(std::size_t size);
void* __real_calloc(std::size_t count, std::size_t size);
void* __real_realloc(void* ptr, std::size_t size);
void __real_free(void* ptr);
void* __real_aligned_alloc(std::size_t alignment, std::size_t size);
int __real_posix_memalign(void** out, std::size_t alignment, std::size_t size);
}

namespace {

thread_local bool t_counting = false;
std::atomic<std::size_t> g_news{0};
std::atomic<std::size_t> g_deletes{0};
std::atomic<std::size_t> g_mallocs{0};
std::atomic<std::size_t> g_frees{0};

void note(std::atomic<std::size_t>& counter) noexcept {
  if (t_counting) counter.fetch_add(1, std::memory_order_relaxed);
}

void* allocate(std::size_t size) {
  if (size == 0) size = 1;
  for (;;) {
    if (void* p = __real_malloc(size)) return p;
    const std::new_handler handler = std::get_new_handler();
    if (handler == nullptr) throw std::bad_alloc();
    handler();
  }
}

void* allocate_aligned(std::size_t size, std::align_val_t align) {
  std::size_t alignment = static_cast<std::size_t>(align);
  if (alignment < sizeof(void*)) alignment = sizeof(void*);
  if (size == 0) size = 1;
  for (;;) {
    void* p = nullptr;
    if (__real_posix_memalign(&p, alignment, size) == 0) return p;
    const std::new_handler handler = std::get_new_handler();
    if (handler == nullptr) throw std::bad_alloc();
    handler();
  }
}

void* allocate_nothrow(std::size_t size) noexcept {
  try {
    return allocate(size);
  } catch (...) {
    return nullptr;
  }
}

void* allocate_aligned_nothrow(std::size_t size, std::align_val_t align) noexcept {
  try {
    return allocate_aligned(size, align);
  } catch (...) {
    return nullptr;
  }
}

void release(void* p) noexcept {
  note(g_deletes);
  __real_free(p);
}

}  // namespace

namespace fastnav::test {

void start_counting() noexcept {
  g_news = 0;
  g_deletes = 0;
  g_mallocs = 0;
  g_frees = 0;
  t_counting = true;
}

AllocCounts stop_counting() noexcept {
  t_counting = false;
  AllocCounts c;
  c.news = g_news.load();
  c.deletes = g_deletes.load();
  c.mallocs = g_mallocs.load();
  c.frees = g_frees.load();
  return c;
}

}  // namespace fastnav::test

// ---- the C allocator, wrapped -----------------------------------------------------------------
extern "C" {
void* __wrap_malloc(std::size_t size) {
  note(g_mallocs);
  return __real_malloc(size);
}
void* __wrap_calloc(std::size_t count, std::size_t size) {
  note(g_mallocs);
  return __real_calloc(count, size);
}
void* __wrap_realloc(void* ptr, std::size_t size) {
  note(g_mallocs);
  return __real_realloc(ptr, size);
}
void __wrap_free(void* ptr) {
  note(g_frees);
  __real_free(ptr);
}
void* __wrap_aligned_alloc(std::size_t alignment, std::size_t size) {
  note(g_mallocs);
  return __real_aligned_alloc(alignment, size);
}
int __wrap_posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  note(g_mallocs);
  return __real_posix_memalign(out, alignment, size);
}
}

// ---- every replaceable global operator new and delete -----------------------------------------
void* operator new(std::size_t size) {
  note(g_news);
  return allocate(size);
}
void* operator new[](std::size_t size) {
  note(g_news);
  return allocate(size);
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  note(g_news);
  return allocate_nothrow(size);
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  note(g_news);
  return allocate_nothrow(size);
}
void* operator new(std::size_t size, std::align_val_t align) {
  note(g_news);
  return allocate_aligned(size, align);
}
void* operator new[](std::size_t size, std::align_val_t align) {
  note(g_news);
  return allocate_aligned(size, align);
}
void* operator new(std::size_t size, std::align_val_t align, const std::nothrow_t&) noexcept {
  note(g_news);
  return allocate_aligned_nothrow(size, align);
}
void* operator new[](std::size_t size, std::align_val_t align, const std::nothrow_t&) noexcept {
  note(g_news);
  return allocate_aligned_nothrow(size, align);
}

void operator delete(void* p) noexcept { release(p); }
void operator delete[](void* p) noexcept { release(p); }
void operator delete(void* p, std::size_t) noexcept { release(p); }
void operator delete[](void* p, std::size_t) noexcept { release(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { release(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { release(p); }
void operator delete(void* p, std::align_val_t) noexcept { release(p); }
void operator delete[](void* p, std::align_val_t) noexcept { release(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { release(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { release(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { release(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { release(p); }
