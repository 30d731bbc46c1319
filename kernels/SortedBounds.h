#pragma once
// std::lower_bound and std::upper_bound over a sorted float array without a branch on the data:
// each halving step is a conditional move, so a search costs its log2(n) dependent loads and no
// mispredicted jumps (on planes of a few hundred hits std::lower_bound's jumps went either way:
// Khuong and Morin, "Array layouts for comparison-based searching", 2017). The same index as the
// std:: functions for any sorted input without NaNs. The tracking's window searches count the
// same index with vectors from the block index below (kernels/BlockedBounds-inl.h), in place of
// the chain of dependent loads.
#include <cstddef>

namespace velobench {

// The first i in [0, n) with !(a[i] < v), or n.
inline std::ptrdiff_t firstNotBelow(const float* a, std::ptrdiff_t n, float v) {
  if (n <= 0) return 0;
  const float* base = a;
  while (n > 1) {
    const std::ptrdiff_t half = n / 2;
    base = base[half] < v ? base + half : base;
    n -= half;
  }
  return (base - a) + (*base < v);
}

// The first i in [0, n) with v < a[i], or n.
inline std::ptrdiff_t firstAbove(const float* a, std::ptrdiff_t n, float v) {
  if (n <= 0) return 0;
  const float* base = a;
  while (n > 1) {
    const std::ptrdiff_t half = n / 2;
    base = !(v < base[half]) ? base + half : base;
    n -= half;
  }
  return (base - a) + !(v < *base);
}

// The index the vector searches count over (blockedBound, kernels/BlockedBounds-inl.h): the last
// value of each full block of kSortedBlock values of a[0, n), into blockLast; returns how many.
inline constexpr int kSortedBlock = 8;
inline int indexSortedBlocks(const float* a, int n, float* blockLast) {
  int blocks = 0;
  for (int last = kSortedBlock - 1; last < n; last += kSortedBlock) blockLast[blocks++] = a[last];
  return blocks;
}

}  // namespace velobench
