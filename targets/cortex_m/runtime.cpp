// The C runtime the image needs, since it links no C library (-nostdlib): the four functions
// GCC requires of a freestanding environment (it may emit calls to them for copies and
// zero-fills) and newlib libm's errno location. No allocator: malloc, free, _sbrk and
// operator new exist nowhere in the image, so any use of them fails the link.
// Compiled with -fno-tree-loop-distribute-patterns, so the loops below are not turned back
// into calls to themselves.
#include <cstddef>
#include <cstdint>

extern "C" {

void* memcpy(void* dst, const void* src, std::size_t n) {
  auto* d = static_cast<unsigned char*>(dst);
  const auto* s = static_cast<const unsigned char*>(src);
  while (n-- > 0) *d++ = *s++;
  return dst;
}

void* memmove(void* dst, const void* src, std::size_t n) {
  auto* d = static_cast<unsigned char*>(dst);
  const auto* s = static_cast<const unsigned char*>(src);
  if (d < s) {
    while (n-- > 0) *d++ = *s++;
  } else {
    while (n-- > 0) d[n] = s[n];
  }
  return dst;
}

void* memset(void* dst, int value, std::size_t n) {
  auto* d = static_cast<unsigned char*>(dst);
  while (n-- > 0) *d++ = static_cast<unsigned char>(value);
  return dst;
}

int memcmp(const void* a, const void* b, std::size_t n) {
  const auto* x = static_cast<const unsigned char*>(a);
  const auto* y = static_cast<const unsigned char*>(b);
  for (; n > 0; --n, ++x, ++y)
    if (*x != *y) return *x < *y ? -1 : 1;
  return 0;
}

// newlib's libm reports domain errors (sqrt of a negative number, fmod by zero) in errno.
int* __errno() {
  static int error_number = 0;
  return &error_number;
}

}  // extern "C"
