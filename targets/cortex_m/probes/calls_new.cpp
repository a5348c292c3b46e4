// Link proof: an image whose code uses operator new must fail to link (no C++ library, no heap).
#include <new>

#include "startup.hpp"

int fastnav_main() noexcept {
  int* volatile p = new (std::nothrow) int(3);
  return p == nullptr ? 1 : 0;
}
