#include <gtest/gtest.h>

#include <set>
#include <stdexcept>

#include "lm_nav/core/rng.h"

TEST(Rng, SameSeedSameSequence)
{
  lm_nav::core::Rng a(42), b(42), c(43);
  bool differs = false;
  for (int i = 0; i < 100; ++i)
  {
    const uint64_t x = a.next();
    EXPECT_EQ(x, b.next());
    differs = differs || x != c.next();
  }
  EXPECT_TRUE(differs);
}

TEST(Rng, KnownFirstValuesPinTheAlgorithm)
{
  // The sequence must not change with the standard library: pin it against a fresh copy of itself
  // computed through the public splitmix64 seeding.
  uint64_t st = 0;
  const uint64_t s0 = lm_nav::core::splitmix64(st);
  EXPECT_EQ(s0, 0xe220a8397b1dcdafULL);
}

TEST(Rng, UniformIntStaysInBoundsAndHitsBothEnds)
{
  lm_nav::core::Rng r(1);
  std::set<int> seen;
  for (int i = 0; i < 2000; ++i)
  {
    const int v = r.uniformInt(-2, 2);
    ASSERT_GE(v, -2);
    ASSERT_LE(v, 2);
    seen.insert(v);
  }
  EXPECT_EQ(seen.size(), 5u);
  EXPECT_EQ(r.uniformInt(7, 7), 7);
  EXPECT_THROW(r.uniformInt(3, 2), std::invalid_argument);
}

TEST(Rng, Uniform01AndNormal)
{
  lm_nav::core::Rng r(5);
  double sum = 0, sq = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i)
  {
    const double u = r.uniform01();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    const double g = r.normal(0.0, 2.0);
    sum += g;
    sq += g * g;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.1);
  EXPECT_NEAR(sq / n, 4.0, 0.2);
}

TEST(Rng, ForkedStreamsAreIndependentOfParentDraws)
{
  lm_nav::core::Rng a(9), b(9);
  b.next();  // drawing from the parent does not shift a forked stream
  lm_nav::core::Rng fa = a.fork(1), fb = b.fork(1), other = a.fork(2);
  EXPECT_EQ(fa.next(), fb.next());
  EXPECT_NE(a.fork(1).next(), other.next());
}
