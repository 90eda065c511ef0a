#include "xorshift_jump.hpp"

#include <stdexcept>
#include <unordered_map>
#include <vector>

namespace ndacatch::xorshift {
namespace {

constexpr int kDegree = 128;

// The characteristic polynomial's coefficients below x^128 (the leading one
// implied), by Berlekamp-Massey on bit 0 of s0 over 2 x 128 + 16 steps from
// an arbitrary nonzero state: the shortest linear recurrence of a sequence of
// a full-period generator is its characteristic polynomial.
Poly characteristic_low() {
  std::uint64_t s0 = 0x9e3779b97f4a7c15ull, s1 = 0xbf58476d1ce4e5b9ull;
  std::vector<int> bits(2 * kDegree + 16);
  for (int& b : bits) {
    b = static_cast<int>(s0 & 1u);
    next(s0, s1);
  }
  // Connection polynomial C(x) = 1 + c_1 x + ... + c_L x^L: s_k = sum c_i s_(k-i).
  std::vector<int> C(bits.size() + 1, 0), B(bits.size() + 1, 0);
  C[0] = B[0] = 1;
  int L = 0, m = 1;
  for (int k = 0; k < static_cast<int>(bits.size()); ++k) {
    int d = bits[k];
    for (int i = 1; i <= L; ++i) d ^= C[i] & bits[k - i];
    if (d == 0) {
      ++m;
      continue;
    }
    const std::vector<int> previous = C;
    for (std::size_t i = 0; i + m < C.size(); ++i) C[i + m] ^= B[i];
    if (2 * L <= k) {
      L = k + 1 - L;
      B = previous;
      m = 1;
    } else {
      ++m;
    }
  }
  if (L != kDegree) throw std::logic_error("xorshift128+: the recurrence found is not of degree 128");
  // p(x) = x^L C(1/x): the coefficient of x^j is c_(L-j).
  Poly low = 0;
  for (int j = 0; j < kDegree; ++j)
    if (C[kDegree - j]) low |= Poly{1} << j;
  return low;
}

const Poly& p_low() {
  static const Poly p = characteristic_low();
  return p;
}

// r x mod p.
Poly times_x(Poly r) {
  const bool carry = (r >> (kDegree - 1)) & 1u;
  r <<= 1;
  return carry ? r ^ p_low() : r;
}

Poly multiply_mod(Poly a, Poly b) {
  Poly r = 0;
  for (int i = kDegree - 1; i >= 0; --i) {
    r = times_x(r);
    if ((b >> i) & 1u) r ^= a;
  }
  return r;
}

Poly power_of_x(std::uint64_t n) {
  Poly r = 1;
  for (int bit = 63; bit >= 0; --bit) {
    if (r != 1) r = multiply_mod(r, r);
    if ((n >> bit) & 1u) r = times_x(r);
  }
  return r;
}

}  // namespace

Poly jump_polynomial(std::uint64_t n) {
  thread_local std::unordered_map<std::uint64_t, Poly> cache;
  if (const auto it = cache.find(n); it != cache.end()) return it->second;
  if (cache.size() >= 4096) cache.clear();  // bounds the memory of a caller with ever-new offsets
  return cache[n] = power_of_x(n);
}

void jump(Poly r, std::uint64_t& s0, std::uint64_t& s1) {
  std::uint64_t a0 = 0, a1 = 0;
  for (int i = 0; i < kDegree; ++i) {
    if ((r >> i) & 1u) a0 ^= s0, a1 ^= s1;
    next(s0, s1);
  }
  s0 = a0, s1 = a1;
}

}  // namespace ndacatch::xorshift
