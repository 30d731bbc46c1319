#pragma once
// The nearest-in-phi candidate counts N that the kernels and the tracking are compiled for, each
// a compile-time constant (the insertion network of NearestPhi-inl.h is unrolled into N
// registers). Listed here once; everything that takes an N dispatches through withCandidateCount.
#include <array>
#include <stdexcept>
#include <string>
#include <utility>

namespace velobench {

using CompiledCandidateCounts = std::integer_sequence<int, 1, 2, 3, 4, 6, 8, 10, 12, 16>;

template <int... N>
constexpr std::array<int, sizeof...(N)> toArray(std::integer_sequence<int, N...>) {
  return {N...};
}
inline constexpr auto kCandidateCounts = toArray(CompiledCandidateCounts{});

constexpr bool isCompiledCandidateCount(int n) {
  for (int k : kCandidateCounts)
    if (k == n) return true;
  return false;
}

inline std::string candidateCountList() {
  std::string out;
  for (int k : kCandidateCounts) out += (out.empty() ? "" : ", ") + std::to_string(k);
  return out;
}

// std::invalid_argument naming the compiled counts when n is not one of them.
inline void requireCompiledCandidateCount(int n) {
  if (!isCompiledCandidateCount(n)) throw std::invalid_argument("N = " + std::to_string(n) + " is not compiled in (" + candidateCountList() + ")");
}

// Calls f(std::integral_constant<int, N>{}) for the compiled N equal to n; an N that is not
// compiled in is an error, wherever it comes from.
template <typename F, int... N>
decltype(auto) withCandidateCountIn(int n, F&& f, std::integer_sequence<int, N...>) {
  using R = decltype(f(std::integral_constant<int, 1>{}));
  if constexpr (std::is_void_v<R>) {
    const bool found = ((n == N ? (f(std::integral_constant<int, N>{}), true) : false) || ...);
    if (!found) requireCompiledCandidateCount(n);
  } else {
    R result{};
    const bool found = ((n == N ? (result = f(std::integral_constant<int, N>{}), true) : false) || ...);
    if (!found) requireCompiledCandidateCount(n);
    return result;
  }
}
template <typename F>
decltype(auto) withCandidateCount(int n, F&& f) {
  return withCandidateCountIn(n, std::forward<F>(f), CompiledCandidateCounts{});
}

}  // namespace velobench
