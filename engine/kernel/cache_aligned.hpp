#pragma once
// std::vector storage on 64-byte boundaries (one AVX-512 register, one cache line), for the
// fast kernel's ring buffers.
#include <cstddef>
#include <new>
#include <vector>

namespace brittle {

template <class T> struct CacheAligned {
  using value_type = T;
  CacheAligned() = default;
  template <class U> CacheAligned(const CacheAligned<U>&) {}
  T* allocate(std::size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t(64))); }
  void deallocate(T* p, std::size_t) { ::operator delete(p, std::align_val_t(64)); }
  template <class U> bool operator==(const CacheAligned<U>&) const { return true; }
  template <class U> bool operator!=(const CacheAligned<U>&) const { return false; }
};
template <class T> using AlignedVector = std::vector<T, CacheAligned<T>>;

}  // namespace brittle
