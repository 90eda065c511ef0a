// Jump-ahead for xorshift128+ (the sensor noise's generators): the state n
// steps on, in 128 steps whatever n, so a frame's noise can start at any row
// and still be the values the whole frame's stream has there. Internal to the
// vision layer.
//
// The generator's step is linear over GF(2) on its 128 state bits: s' = T s.
// With p the characteristic polynomial of T (degree 128, from
// Berlekamp-Massey on one state bit's sequence), T^n = r(T) for
// r = x^n mod p (Cayley-Hamilton), and r(T) s = sum over the set bits i of r
// of T^i s: 128 steps of the generator, summing (xor) the states where r's
// bit is set. The method of Haramoto et al., "Efficient jump ahead for
// F2-linear random number generators", INFORMS J. Computing 20 (2008).
#pragma once

#include <cstdint>

namespace ndacatch::xorshift {

// A polynomial over GF(2) of degree < 128, bit i the coefficient of x^i
// (__extension__: GCC's and Clang's 128-bit integer, not ISO C++).
__extension__ typedef unsigned __int128 Poly;

// x^n mod p. Cached per thread by n (a camera's
// windows start at a few hundred distinct offsets).
Poly jump_polynomial(std::uint64_t n);

// (s0, s1) advanced by the steps whose jump polynomial is r.
void jump(Poly r, std::uint64_t& s0, std::uint64_t& s1);

// One step of xorshift128+ (a = 23, b = 18, c = 5); returns the output s0 + s1
// of the state before it.
inline std::uint64_t next(std::uint64_t& s0, std::uint64_t& s1) {
  std::uint64_t a = s0;
  const std::uint64_t b = s1;
  const std::uint64_t result = a + b;
  s0 = b;
  a ^= a << 23;
  s1 = a ^ b ^ (a >> 18) ^ (b >> 5);
  return result;
}

}  // namespace ndacatch::xorshift
