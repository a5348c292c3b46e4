// Link proof: an image whose code calls malloc must fail to link (no C library, no heap).
#include <cstdlib>

#include "startup.hpp"

int fastnav_main() noexcept {
  void* volatile p = std::malloc(16);
  return p == nullptr ? 1 : 0;
}
