// Temporal sensor noise: independent per pixel and per frame, approximately
// normal, cheap enough for every frame of a 1 kHz camera.
//
// Each value is an analog sample rounded to whole gray levels. The analog
// sample is a sum of seven uniform 4-bit draws (Irwin-Hall: excess kurtosis
// -0.17, tails cut at 4.3 sigma) centred and scaled, plus a uniform dither
// that makes it continuous (so the rounding is unbiased and the histogram
// follows the normal density, not the sum's lattice); its variance is
// std^2. The rounding adds the quantisation variance 1/12 level^2, as an
// 8-bit camera's does (EMVA 1288 counts quantisation noise separately from
// the temporal noise too): the output's std is sqrt(std^2 + 1/12). Below
// std = 0.29 (1/sqrt 12) the analog part is the dither alone and the output
// is 0.
//
// The bits come from eight xorshift128+ generators seeded by splitmix64 from
// one 64-bit key, so a frame is a pure function of (key, std, size): the
// renderer draws the key from the trial's rng, and the same seed gives the
// same images.
#pragma once

#include <cstddef>
#include <cstdint>

namespace ndacatch {

// How RenderOptions::noise_std is applied.
enum class NoiseModel {
  // One fixed field of 2^18 normals read at a random offset per frame: the
  // same pattern every frame, shifted (fast; kept for records made with it).
  FixedField,
  // Independent per pixel and per frame (sensor_noise below): a real sensor's
  // temporal noise.
  Independent,
};

// Writes values [first, first + n) of the noise keyed by `key`, with standard
// deviation std_dev (gray levels, in [0, 36]), into out: the same values
// whatever `first` (a window's rows cost their own length, not the rows
// above them: the generators jump ahead). Throws std::invalid_argument for a
// bad std_dev or a null out with n > 0.
void sensor_noise(std::uint64_t key, double std_dev, std::int8_t* out, std::size_t n, std::size_t first = 0);

// The largest |value| sensor_noise writes for std_dev (its tails are cut at
// about 4.3 std): a pixel further than this from a level stays on its side
// of it whatever the noise.
int sensor_noise_bound(double std_dev);

namespace detail {
// The implementations, each giving the same values: plain C++, SSE2 and AVX2
// (chosen at run time when the CPU has it). sensor_noise uses the fastest
// available; tests compare the others with Scalar.
enum class NoisePath { Scalar, Sse2, Avx2 };
bool available(NoisePath path);
void sensor_noise_by(NoisePath path, std::uint64_t key, double std_dev, std::int8_t* out, std::size_t n,
                     std::size_t first = 0);
}  // namespace detail

}  // namespace ndacatch
