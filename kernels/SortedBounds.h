#pragma once
// std::lower_bound and std::upper_bound over a sorted float array without a branch on the data:
// each halving step is a conditional move, so a search costs its log2(n) dependent loads and no
// mispredicted jumps (a window search makes a few per vector of candidates, on planes of a few
// hundred hits, where std::lower_bound's jumps went either way: Khuong and Morin, "Array layouts
// for comparison-based searching", 2017). The same index as the std:: functions for any sorted
// input without NaNs. The searches from a hint (...From) branch on the data while they step out
// from the hint and pay where the answer lies near it.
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

// The same bounds searched outwards from `hint` (any index; one outside [0, n] is clamped): steps
// of 1, 2, 4, ... bracket the answer, and the bisection above finds it within the bracket: about
// 2 log2 of the distance from the hint in steps instead of log2(n), with branches where the steps
// stop. For searches made in phi order (the extension's windows of candidates sorted by phi),
// whose answers lie a few hits from the previous one's. before(x): x lies before the answer
// (x < v for the lower bound, !(v < x) for the upper one).
template <class Before, class Bisect>
inline std::ptrdiff_t searchOutFrom(const float* a, std::ptrdiff_t n, std::ptrdiff_t hint, Before before, Bisect bisect) {
  hint = hint < 0 ? 0 : hint > n ? n : hint;
  std::ptrdiff_t lo, hi;  // the answer lies in [lo, hi]
  if (hint < n && before(a[hint])) {
    lo = hint + 1;
    std::ptrdiff_t step = 1;
    while (lo + step - 1 < n && before(a[lo + step - 1])) {
      lo += step;
      step *= 2;
    }
    hi = lo + step - 1 < n ? lo + step - 1 : n;
  } else {
    hi = hint;
    std::ptrdiff_t step = 1;
    while (hi - step >= 0 && !before(a[hi - step])) {
      hi -= step;
      step *= 2;
    }
    lo = hi - step + 1 > 0 ? hi - step + 1 : 0;
  }
  return lo + bisect(a + lo, hi - lo);
}
inline std::ptrdiff_t firstNotBelowFrom(const float* a, std::ptrdiff_t n, float v, std::ptrdiff_t hint) {
  return searchOutFrom(a, n, hint, [v](float x) { return x < v; }, [v](const float* b, std::ptrdiff_t m) { return firstNotBelow(b, m, v); });
}
inline std::ptrdiff_t firstAboveFrom(const float* a, std::ptrdiff_t n, float v, std::ptrdiff_t hint) {
  return searchOutFrom(a, n, hint, [v](float x) { return !(v < x); }, [v](const float* b, std::ptrdiff_t m) { return firstAbove(b, m, v); });
}

}  // namespace velobench
