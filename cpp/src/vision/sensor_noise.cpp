#include "ndacatch/vision/sensor_noise.hpp"

#include "xorshift_jump.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#endif

namespace ndacatch {
namespace {

// Eight xorshift128+ generators (four pairs, one SIMD register each) give 512
// bits per block of 16 values: two 16-bit words per value, seven nibbles
// summed and one nibble of dither.
constexpr int kGenerators = 8;
constexpr std::size_t kBlock = 16;
// t = 2 (sum of seven uniform nibbles) - 105: symmetric about 0, |t| <= 105,
// variance 4 * 7 * 255 / 12 = 595.
constexpr int kOffset = 105;
const double kSigmaT = std::sqrt(595.0);

std::uint64_t splitmix64(std::uint64_t& z) {
  std::uint64_t x = (z += 0x9e3779b97f4a7c15ull);
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

struct Seeds {
  std::array<std::uint64_t, kGenerators> s0, s1;
};

// Generator 2 g + l is lane l of register g.
Seeds seeds(std::uint64_t key) {
  Seeds s;
  for (int k = 0; k < kGenerators; ++k) {
    s.s0[k] = splitmix64(key);
    s.s1[k] = splitmix64(key);
    if (s.s0[k] == 0 && s.s1[k] == 0) s.s1[k] = 1;  // xorshift's one forbidden state
  }
  return s;
}

// value = floor((t * multiplier + dither) / 2^shift) in 16-bit arithmetic,
// dither = (2 d + 1) 2^(shift - 5) for the dither nibble d: a uniform offset
// in (0, 1) that turns the lattice of t into a continuous analog value, so
// the rounding to whole levels is unbiased and the histogram smooth. The
// analog part (t scaled, plus the dither's 1/12) has variance std^2; the
// floor adds the quantisation's 1/12. The largest shift whose sum cannot
// overflow keeps the scale exact to 0.3 %.
struct Scale {
  int multiplier = 0, shift = 5;
};

Scale scale_for(double std_dev) {
  if (!(std_dev >= 0 && std_dev <= 36))
    throw std::invalid_argument("noise std must be in [0, 36] gray levels, got " + std::to_string(std_dev));
  const double c = std::sqrt(std::max(std_dev * std_dev - 1.0 / 12, 0.0)) / kSigmaT;
  for (int shift = 14; shift > 5; --shift) {
    const long m = std::lround(std::ldexp(c, shift));
    if (kOffset * m + (1L << shift) <= 32767) return {static_cast<int>(m), shift};
  }
  return {static_cast<int>(std::lround(std::ldexp(c, 5))), 5};  // std 36 needs shift 7: not reached
}

using xorshift::next;

int nibble_sum(std::uint64_t x, int nibbles) {
  int s = 0;
  for (int i = 0; i < nibbles; ++i) s += static_cast<int>((x >> (4 * i)) & 15u);
  return s;
}

// From word a (four nibbles) and word b (three nibbles, then the dither).
std::int8_t value(std::uint64_t a, std::uint64_t b, const Scale& sc) {
  const int t = 2 * (nibble_sum(a, 4) + nibble_sum(b, 3)) - kOffset;
  const int dither = static_cast<int>(2 * (b >> 12) + 1) << (sc.shift - 5);
  const int r = (t * sc.multiplier + dither) >> sc.shift;  // arithmetic shift: floor, as _mm_sra_epi16
  return static_cast<std::int8_t>(std::clamp(r, -128, 127));
}

// One block of 16 values, each from word k % 8 of registers (0, 1) or (2, 3).
void scalar_block(Seeds& s, const Scale& sc, std::int8_t* out) {
  std::array<std::uint64_t, kGenerators> r;
  for (int k = 0; k < kGenerators; ++k) r[k] = next(s.s0[k], s.s1[k]);
  const auto word = [&](int reg, int k) { return (r[2 * reg + k / 4] >> (16 * (k % 4))) & 0xffffu; };
  for (int k = 0; k < 16; ++k) {
    const int reg = k < 8 ? 0 : 2;
    out[k] = value(word(reg, k % 8), word(reg + 1, k % 8), sc);
  }
}

#if defined(__SSE2__)
struct Generator {
  __m128i s0, s1;
};

inline __m128i next(Generator& g) {
  __m128i a = g.s0;
  const __m128i b = g.s1;
  const __m128i result = _mm_add_epi64(a, b);
  g.s0 = b;
  a = _mm_xor_si128(a, _mm_slli_epi64(a, 23));
  g.s1 = _mm_xor_si128(_mm_xor_si128(a, b), _mm_xor_si128(_mm_srli_epi64(a, 18), _mm_srli_epi64(b, 5)));
  return result;
}

void simd_noise(Seeds& seeds, const Scale& sc, std::int8_t* out, std::size_t blocks) {
  std::array<Generator, kGenerators / 2> g;
  for (int k = 0; k < kGenerators / 2; ++k) {
    g[k].s0 = _mm_set_epi64x(static_cast<long long>(seeds.s0[2 * k + 1]), static_cast<long long>(seeds.s0[2 * k]));
    g[k].s1 = _mm_set_epi64x(static_cast<long long>(seeds.s1[2 * k + 1]), static_cast<long long>(seeds.s1[2 * k]));
  }
  const __m128i low_nibbles = _mm_set1_epi16(0x0f0f), low_byte = _mm_set1_epi16(0x00ff);
  const __m128i three_nibbles = _mm_set1_epi16(0x0fff), one = _mm_set1_epi16(1);
  const __m128i offset = _mm_set1_epi16(kOffset), mult = _mm_set1_epi16(static_cast<short>(sc.multiplier));
  const __m128i dither_shift = _mm_cvtsi32_si128(sc.shift - 5), shift = _mm_cvtsi32_si128(sc.shift);
  // Per 16-bit word: nibbles 0 + 1 in its low byte, 2 + 3 in its high byte.
  const auto pair_sums = [&](__m128i r) {
    return _mm_add_epi16(_mm_and_si128(r, low_nibbles), _mm_and_si128(_mm_srli_epi16(r, 4), low_nibbles));
  };
  const auto values = [&](__m128i a, __m128i b) {
    const __m128i pairs = _mm_add_epi16(pair_sums(a), pair_sums(_mm_and_si128(b, three_nibbles)));
    const __m128i sum = _mm_add_epi16(_mm_and_si128(pairs, low_byte), _mm_srli_epi16(pairs, 8));
    const __m128i t = _mm_sub_epi16(_mm_add_epi16(sum, sum), offset);
    const __m128i d = _mm_add_epi16(_mm_add_epi16(_mm_srli_epi16(b, 12), _mm_srli_epi16(b, 12)), one);
    const __m128i v = _mm_add_epi16(_mm_mullo_epi16(t, mult), _mm_sll_epi16(d, dither_shift));
    return _mm_sra_epi16(v, shift);
  };
  for (std::size_t b = 0; b < blocks; ++b) {
    const __m128i r0 = next(g[0]), r1 = next(g[1]), r2 = next(g[2]), r3 = next(g[3]);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + b * kBlock), _mm_packs_epi16(values(r0, r1), values(r2, r3)));
  }
  for (int k = 0; k < kGenerators / 2; ++k) {  // hand the states back for the tail
    alignas(16) std::uint64_t lanes[2];
    _mm_store_si128(reinterpret_cast<__m128i*>(lanes), g[k].s0);
    seeds.s0[2 * k] = lanes[0], seeds.s0[2 * k + 1] = lanes[1];
    _mm_store_si128(reinterpret_cast<__m128i*>(lanes), g[k].s1);
    seeds.s1[2 * k] = lanes[0], seeds.s1[2 * k + 1] = lanes[1];
  }
}
#endif

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define NDACATCH_NOISE_AVX2 1
// The SSE2 path two registers wide: generator registers 0 and 2 in one
// 256-bit register, 1 and 3 in the other, so each step yields the block's
// values 0-7 in the low half and 8-15 in the high half. Compiled for AVX2
// alone (helpers inlined into it) and chosen at run time.
#define NDACATCH_AVX2 __attribute__((target("avx2"), always_inline)) inline

struct Generator2 {
  __m256i s0, s1;
};

NDACATCH_AVX2 __m256i next(Generator2& g) {
  __m256i a = g.s0;
  const __m256i b = g.s1;
  const __m256i result = _mm256_add_epi64(a, b);
  g.s0 = b;
  a = _mm256_xor_si256(a, _mm256_slli_epi64(a, 23));
  g.s1 = _mm256_xor_si256(_mm256_xor_si256(a, b), _mm256_xor_si256(_mm256_srli_epi64(a, 18), _mm256_srli_epi64(b, 5)));
  return result;
}

// Generators (lo, hi) of the SSE2 layout as one register.
NDACATCH_AVX2 __m256i join(const std::array<std::uint64_t, kGenerators>& v, int lo, int hi) {
  return _mm256_set_epi64x(static_cast<long long>(v[2 * hi + 1]), static_cast<long long>(v[2 * hi]),
                           static_cast<long long>(v[2 * lo + 1]), static_cast<long long>(v[2 * lo]));
}

NDACATCH_AVX2 void split(const __m256i& r, std::array<std::uint64_t, kGenerators>& v, int lo, int hi) {
  alignas(32) std::uint64_t lanes[4];
  _mm256_store_si256(reinterpret_cast<__m256i*>(lanes), r);
  v[2 * lo] = lanes[0], v[2 * lo + 1] = lanes[1], v[2 * hi] = lanes[2], v[2 * hi + 1] = lanes[3];
}

NDACATCH_AVX2 __m256i pair_sums(__m256i r) {
  const __m256i low_nibbles = _mm256_set1_epi16(0x0f0f);
  return _mm256_add_epi16(_mm256_and_si256(r, low_nibbles), _mm256_and_si256(_mm256_srli_epi16(r, 4), low_nibbles));
}

__attribute__((target("avx2"))) void avx2_noise(Seeds& seeds, const Scale& sc, std::int8_t* out,
                                                std::size_t blocks) {
  Generator2 g[2] = {{join(seeds.s0, 0, 2), join(seeds.s1, 0, 2)}, {join(seeds.s0, 1, 3), join(seeds.s1, 1, 3)}};
  const __m256i low_byte = _mm256_set1_epi16(0x00ff), three_nibbles = _mm256_set1_epi16(0x0fff);
  const __m256i one = _mm256_set1_epi16(1), offset = _mm256_set1_epi16(kOffset);
  const __m256i mult = _mm256_set1_epi16(static_cast<short>(sc.multiplier));
  const __m128i dither_shift = _mm_cvtsi32_si128(sc.shift - 5), shift = _mm_cvtsi32_si128(sc.shift);
  for (std::size_t blk = 0; blk < blocks; ++blk) {
    const __m256i a = next(g[0]), b = next(g[1]);
    const __m256i pairs = _mm256_add_epi16(pair_sums(a), pair_sums(_mm256_and_si256(b, three_nibbles)));
    const __m256i sum = _mm256_add_epi16(_mm256_and_si256(pairs, low_byte), _mm256_srli_epi16(pairs, 8));
    const __m256i t = _mm256_sub_epi16(_mm256_add_epi16(sum, sum), offset);
    const __m256i d = _mm256_add_epi16(_mm256_add_epi16(_mm256_srli_epi16(b, 12), _mm256_srli_epi16(b, 12)), one);
    const __m256i v = _mm256_sra_epi16(
        _mm256_add_epi16(_mm256_mullo_epi16(t, mult), _mm256_sll_epi16(d, dither_shift)), shift);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + blk * kBlock),
                     _mm_packs_epi16(_mm256_castsi256_si128(v), _mm256_extracti128_si256(v, 1)));
  }
  split(g[0].s0, seeds.s0, 0, 2), split(g[0].s1, seeds.s1, 0, 2);
  split(g[1].s0, seeds.s0, 1, 3), split(g[1].s1, seeds.s1, 1, 3);
}
#undef NDACATCH_AVX2
#endif

void check_out(const std::int8_t* out, std::size_t n) {
  if (!out && n > 0) throw std::invalid_argument("out must not be null");
}

// Values [head, head + n) of one more block (head + n <= 16).
void partial_block(Seeds& s, const Scale& sc, std::int8_t* out, std::size_t head, std::size_t n) {
  if (n == 0) return;
  std::int8_t block[kBlock];
  scalar_block(s, sc, block);
  std::copy(block + head, block + head + n, out);
}

// The generators as they stand before block `blocks` of the stream.
void skip_blocks(Seeds& s, std::uint64_t blocks) {
  if (blocks == 0) return;
  const auto r = xorshift::jump_polynomial(blocks);
  for (int k = 0; k < kGenerators; ++k) xorshift::jump(r, s.s0[k], s.s1[k]);
}

}  // namespace

namespace detail {

bool available(NoisePath path) {
  switch (path) {
    case NoisePath::Scalar: return true;
#if defined(__SSE2__)
    case NoisePath::Sse2: return true;
#endif
#if defined(NDACATCH_NOISE_AVX2)
    case NoisePath::Avx2: return __builtin_cpu_supports("avx2");
#endif
    default: return false;
  }
}

void sensor_noise_by(NoisePath path, std::uint64_t key, double std_dev, std::int8_t* out, std::size_t n,
                     std::size_t first) {
  if (!available(path)) throw std::invalid_argument("this noise path is not available on this machine");
  const Scale sc = scale_for(std_dev);
  check_out(out, n);
  Seeds s = seeds(key);
  skip_blocks(s, first / kBlock);
  if (const std::size_t head = first % kBlock; head > 0 && n > 0) {
    const std::size_t m = std::min(n, kBlock - head);
    partial_block(s, sc, out, head, m);
    out += m, n -= m;
  }
  const std::size_t blocks = n / kBlock;
  switch (path) {
#if defined(NDACATCH_NOISE_AVX2)
    case NoisePath::Avx2: avx2_noise(s, sc, out, blocks); break;
#endif
#if defined(__SSE2__)
    case NoisePath::Sse2: simd_noise(s, sc, out, blocks); break;
#endif
    default:
      for (std::size_t b = 0; b < blocks; ++b) scalar_block(s, sc, out + b * kBlock);
  }
  partial_block(s, sc, out + blocks * kBlock, 0, n % kBlock);
}

}  // namespace detail

int sensor_noise_bound(double std_dev) {
  const Scale sc = scale_for(std_dev);
  // value() at t = +-kOffset with the largest and the smallest dither.
  const int high = (kOffset * sc.multiplier + (31 << (sc.shift - 5))) >> sc.shift;
  const int low = (-kOffset * sc.multiplier + (1 << (sc.shift - 5))) >> sc.shift;
  return std::min(std::max(high, -low), 128);
}

void sensor_noise(std::uint64_t key, double std_dev, std::int8_t* out, std::size_t n, std::size_t first) {
  using detail::NoisePath;
  static const NoisePath best = detail::available(NoisePath::Avx2)   ? NoisePath::Avx2
                                : detail::available(NoisePath::Sse2) ? NoisePath::Sse2
                                                                     : NoisePath::Scalar;
  detail::sensor_noise_by(best, key, std_dev, out, n, first);
}

}  // namespace ndacatch
