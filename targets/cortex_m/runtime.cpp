// The C runtime the image needs, since it links no C library (-nostdlib): the four functions
// GCC requires of a freestanding environment (it may emit calls to them for copies and
// zero-fills), memchr and strlen, newlib libm's errno location, a static destructor registration that
// registers nothing, and the two names vtables refer to (operator
// delete, __cxa_pure_virtual), which trap. No allocator: malloc, free, _sbrk and operator new
// exist nowhere in the image, so any use of them fails the link.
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

// std::string_view's find and the char traits call memchr.
void* memchr(const void* s, int value, std::size_t n) {
  const auto* p = static_cast<const unsigned char*>(s);
  for (; n > 0; --n, ++p)
    if (*p == static_cast<unsigned char>(value)) return const_cast<unsigned char*>(p);
  return nullptr;
}

// GCC turns a counting loop over a string into a call to strlen.
std::size_t strlen(const char* s) {
  std::size_t n = 0;
  while (s[n] != '\0') ++n;
  return n;
}

// Objects with static storage and a destructor (a HAL backend's virtual one) register it at
// construction. The image never ends in a way that runs them (main's return ends the run
// through semihosting; a board resets), so nothing is registered and nothing is run.
void* __dso_handle = nullptr;
int __aeabi_atexit(void*, void (*)(void*), void*) { return 0; }

// newlib's libm reports domain errors (sqrt of a negative number, fmod by zero) in errno.
int* __errno() {
  static int error_number = 0;
  return &error_number;
}

void __cxa_pure_virtual() { __builtin_trap(); }

}  // extern "C"

// A class with a virtual destructor (every HAL interface) has a deleting destructor in its
// vtable, which names operator delete, and an abstract class's vtable names
// __cxa_pure_virtual (above). Nothing can call either: there is no operator new to pair with
// a delete, and no object is used half built. They exist so such vtables link, and trap (a
// fault the board reports) if the impossible happens. operator new stays absent.
void operator delete(void*) noexcept { __builtin_trap(); }
// With -fno-exceptions, the library's checked calls (string_view::substr past the end) end in
// these instead of a throw; the code never makes such a call, and if it did, it traps.
namespace std {
[[noreturn]] void __throw_out_of_range_fmt(const char*, ...) { __builtin_trap(); }
}  // namespace std
void operator delete(void*, std::size_t) noexcept { __builtin_trap(); }
