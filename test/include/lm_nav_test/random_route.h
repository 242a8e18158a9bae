// Seeded routes for property tests, packed by the core's own packer from random sightings.
#ifndef LM_NAV_TEST_CORE_RANDOM_ROUTE_H
#define LM_NAV_TEST_CORE_RANDOM_ROUTE_H

#include <string>

#include "lm_nav/core/rng.h"
#include "lm_nav/core/route.h"

namespace lm_nav
{
namespace test
{
/// `steps` steps over a pool of `colours` landmarks, each seen at a step with probability `p` in a
/// random direction; steps jump now and then, so that step deltas need more than one byte.
inline core::PackedRoute randomRoute(uint64_t seed, int steps, int colours, double p)
{
  static const core::Direction dirs[] = {core::Direction::R, core::Direction::FR, core::Direction::F,
                                         core::Direction::FL, core::Direction::L};
  core::Rng rng(seed);
  core::RoutePacker packer;
  int step = rng.uniformInt(0, 3);
  for (int s = 0; s < steps; ++s)
  {
    step += rng.bernoulli(0.02) ? rng.uniformInt(100, 100000) : 1;
    for (int c = 0; c < colours; ++c)
    {
      if (rng.bernoulli(p))
        packer.add(step, dirs[rng.uniformInt(0, 4)], "c" + std::to_string(c) + std::string(c % 7, 'x'));
    }
  }
  return packer.packed(rng.bernoulli(0.1) ? "" : "food");
}

/// A route of a seeded shape: up to 300 steps, 1 to 40 landmarks, sparse to dense sightings.
inline core::PackedRoute randomRoute(uint64_t seed)
{
  core::Rng shape(seed * 7919);
  const int steps = shape.uniformInt(0, 300);
  const int colours = shape.uniformInt(1, 40);
  return randomRoute(seed, steps, colours, shape.uniform(0.005, 0.3));
}

}  // namespace test
}  // namespace lm_nav

#endif  // LM_NAV_TEST_CORE_RANDOM_ROUTE_H
