// Storage for the vector step's arrays: on 64-byte lines, so that no register of eight doubles
// straddles two (a load across two lines costs two, and forwards from a store less well).
#pragma once

#include <cstddef>
#include <new>

namespace crawlerlab {

// An allocator whose blocks start kSkew bytes past a 64-byte boundary: 0 for an array read
// from its first element, 56 for one read from its second (Crawler::ext(), Cpg's rest
// lengths, whose element 0 is the padding before the first spring).
template <class T, std::size_t kSkew = 0>
struct LineAllocator {
  using value_type = T;
  LineAllocator() = default;
  template <class U>
  LineAllocator(const LineAllocator<U, kSkew>&) {}
  template <class U>
  struct rebind {
    using other = LineAllocator<U, kSkew>;
  };
  T* allocate(std::size_t n) {
    auto* raw = static_cast<unsigned char*>(::operator new(n * sizeof(T) + kSkew, std::align_val_t{64}));
    return reinterpret_cast<T*>(raw + kSkew);
  }
  void deallocate(T* p, std::size_t) {
    ::operator delete(reinterpret_cast<unsigned char*>(p) - kSkew, std::align_val_t{64});
  }
  friend bool operator==(const LineAllocator&, const LineAllocator&) { return true; }
};

}  // namespace crawlerlab
