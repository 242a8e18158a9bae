#include "lm_nav/core/rng.h"

#include <cmath>
#include <stdexcept>

namespace lm_nav
{
namespace core
{
namespace
{
inline uint64_t rotl(uint64_t x, int k)
{
  return (x << k) | (x >> (64 - k));
}
}  // namespace

uint64_t splitmix64(uint64_t& state)
{
  uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

Rng::Rng(uint64_t seed) : seed_(seed)
{
  uint64_t st = seed;
  for (uint64_t& w : s_)
    w = splitmix64(st);
}

uint64_t Rng::next()
{
  const uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

int Rng::uniformInt(int lo, int hi)
{
  if (lo > hi)
    throw std::invalid_argument("Rng::uniformInt: lo > hi");
  const uint64_t range = static_cast<uint64_t>(static_cast<int64_t>(hi) - lo) + 1;
  // Rejection sampling removes the modulo bias.
  const uint64_t limit = UINT64_MAX - (UINT64_MAX % range);
  uint64_t x;
  do
  {
    x = next();
  } while (x >= limit);
  return static_cast<int>(lo + static_cast<int64_t>(x % range));
}

double Rng::uniform01()
{
  return static_cast<double>(next() >> 11) * (1.0 / 9007199254740992.0);
}

double Rng::uniform(double lo, double hi)
{
  return lo + (hi - lo) * uniform01();
}

bool Rng::bernoulli(double p)
{
  return uniform01() < p;
}

double Rng::normal(double mean, double stddev)
{
  double u1 = uniform01();
  while (u1 <= 0.0)
    u1 = uniform01();
  const double u2 = uniform01();
  return mean + stddev * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

Rng Rng::fork(uint64_t stream) const
{
  uint64_t st = seed_ ^ (0xd1b54a32d192ed03ULL * (stream + 1));
  return Rng(splitmix64(st));
}

}  // namespace core
}  // namespace lm_nav
