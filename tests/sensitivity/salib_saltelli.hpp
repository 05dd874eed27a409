#pragma once
// An oracle for tests: SALib's Saltelli sample (SALib.sample.saltelli.sample with
// calc_second_order=False) rewritten from SALib's Python, independently of Boost and of
// sensitivity/sobol.cpp, for up to kMaxSalibDimensions Sobol dimensions (k <= 3 factors).
//
// SALib's sobol_sequence.sample(N, D): 31-bit integers (scale = 31); dimension 1 has every
// direction number m_j = 1, dimension d > 1 takes (a, m_1 .. m_s) from SALib's
// `directions` table (Joe and Kuo's new-joe-kuo-6.21201, rows d = 2 .. 6 below) and
//   V_j = m_j << (31 - j)                          for j <= s,
//   V_j = V_{j-s} ^ (V_{j-s} >> s) ^ XOR_{k=1}^{s-1} ((a >> (s-1-k)) & 1) V_{j-k}   beyond;
// point 0 is the origin, and point n XORs V[c] into point n - 1, c = 1 + the index of the
// lowest zero bit of n - 1 (Gray-code order). x = X / 2^31.
// saltelli.sample: skip_values defaults to max(2^ceil(log2 N), 16) ("a power of 2 >= N, or
// 16; whichever is greater"); base row j is point skip + j; the rows of base row j are
// A_j, then AB_j^i (A_j with column i from B_j) for i = 1 .. k, then B_j, A the first k
// columns of the point and B the last k.

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

namespace firetrack::test {

inline constexpr int kMaxSalibDimensions = 6;
inline constexpr int kSalibScale = 31;  // [bits], SALib's sobol_sequence `scale`

// SALib's `directions` rows for dimensions 2 .. 6: a, then m_1 .. m_s.
inline const std::array<std::vector<std::uint64_t>, kMaxSalibDimensions - 1> kSalibDirections = {{
    {0, 1}, {1, 1, 3}, {1, 1, 3, 1}, {2, 1, 1, 1}, {1, 1, 1, 3, 3}}};

// SALib's default skip_values of saltelli.sample for N base samples.
inline std::uint64_t SalibDefaultSkip(std::uint64_t n) {
  std::uint64_t power = 1;
  while (power < n) power *= 2;
  return std::max<std::uint64_t>(power, 16);
}

// Points 0 .. count - 1 of SALib's sobol_sequence in `dimensions` (<= 6) dimensions.
inline std::vector<std::vector<double>> SalibSobolPoints(std::uint64_t count, int dimensions) {
  int bits = 0;  // L = ceil(log2 count)
  while ((std::uint64_t{1} << bits) < count) ++bits;
  std::vector<std::vector<double>> points(count, std::vector<double>(static_cast<std::size_t>(dimensions), 0.0));
  for (int d = 0; d < dimensions; ++d) {
    std::vector<std::uint64_t> v(static_cast<std::size_t>(bits) + 1, 0);
    if (d == 0) {
      for (int j = 1; j <= bits; ++j) v[j] = std::uint64_t{1} << (kSalibScale - j);
    } else {
      const std::vector<std::uint64_t>& m = kSalibDirections[static_cast<std::size_t>(d - 1)];
      const std::uint64_t a = m[0];
      const int s = static_cast<int>(m.size()) - 1;
      for (int j = 1; j <= std::min(bits, s); ++j) v[j] = m[j] << (kSalibScale - j);
      for (int j = s + 1; j <= bits; ++j) {
        v[j] = v[j - s] ^ (v[j - s] >> s);
        for (int k = 1; k < s; ++k) v[j] ^= ((a >> (s - 1 - k)) & 1) * v[j - k];
      }
    }
    std::uint64_t x = 0;
    for (std::uint64_t n = 1; n < count; ++n) {
      std::uint64_t value = n - 1;
      int c = 1;
      while (value & 1) {
        value >>= 1;
        ++c;
      }
      x ^= v[static_cast<std::size_t>(c)];
      points[n][static_cast<std::size_t>(d)] = static_cast<double>(x) / static_cast<double>(std::uint64_t{1} << kSalibScale);
    }
  }
  return points;
}

// saltelli.sample(problem, n, calc_second_order=False) in unit coordinates (before
// scale_samples): n (k + 2) rows of k values, with SALib's default skip.
inline std::vector<std::vector<double>> SalibSaltelliUnit(int k, std::uint64_t n) {
  const std::uint64_t skip = SalibDefaultSkip(n);
  const std::vector<std::vector<double>> base = SalibSobolPoints(n + skip, 2 * k);
  std::vector<std::vector<double>> rows;
  for (std::uint64_t i = skip; i < n + skip; ++i) {
    const std::vector<double>& p = base[i];
    rows.emplace_back(p.begin(), p.begin() + k);
    for (int c = 0; c < k; ++c) {
      std::vector<double> ab(p.begin(), p.begin() + k);
      ab[static_cast<std::size_t>(c)] = p[static_cast<std::size_t>(k + c)];
      rows.push_back(ab);
    }
    rows.emplace_back(p.begin() + k, p.end());
  }
  return rows;
}

}  // namespace firetrack::test
