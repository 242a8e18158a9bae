// The only source of randomness in the core: an explicitly seeded generator, passed by reference.
#ifndef LM_NAV_CORE_RNG_H
#define LM_NAV_CORE_RNG_H

#include <cstdint>

namespace lm_nav
{
namespace core
{
/// xoshiro256** seeded through splitmix64. Implemented here, not taken from <random>, so that
/// the same seed gives the same numbers with every standard library (distributions in <random>
/// are implementation-defined).
class Rng
{
public:
  explicit Rng(uint64_t seed);

  uint64_t next();
  /// Uniform integer in [lo, hi] (inclusive). Requires lo <= hi.
  int uniformInt(int lo, int hi);
  /// Uniform real in [0, 1).
  double uniform01();
  /// Uniform real in [lo, hi).
  double uniform(double lo, double hi);
  /// True with probability p.
  bool bernoulli(double p);
  /// Normal deviate (Box-Muller, no cached second value so the state is only the four words).
  double normal(double mean, double stddev);

  /// An independent generator for a named sub-stream, derived from this one's seed, so that adding
  /// draws to one component never shifts another component's numbers.
  Rng fork(uint64_t stream) const;

  uint64_t seed() const
  {
    return seed_;
  }

private:
  uint64_t seed_;
  uint64_t s_[4];
};

/// splitmix64 step, also used to derive seeds.
uint64_t splitmix64(uint64_t& state);

}  // namespace core
}  // namespace lm_nav

#endif  // LM_NAV_CORE_RNG_H
