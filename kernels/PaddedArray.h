#pragma once
// Arrays the SIMD kernels read and write whole vectors of: kSlack elements past the size, so
// that a full-width load or store at the end (the compress-store of the emulated and merged
// forms) stays inside the allocation.
#include <cstddef>
#include <vector>

namespace velobench {

inline constexpr int kSlack = 16;  // the widest backend's lane count (simd/Targets.h)

template <typename T>
struct PaddedArray {
  std::vector<T> data;
  T* get() { return data.data(); }
  const T* get() const { return data.data(); }
  // Grows (never shrinks) to n elements and the slack; new elements are zero.
  void reserve(std::size_t n) {
    if (data.size() < n + kSlack) data.resize(n + kSlack);
  }
  T& operator[](std::size_t i) { return data[i]; }
  const T& operator[](std::size_t i) const { return data[i]; }
};

}  // namespace velobench
