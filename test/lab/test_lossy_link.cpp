// The route hand-over over a lossy link: every route taken is the route sent, the delivery rate is
// what the frame arithmetic predicts, and the edges (no loss, total loss, one-byte frames) hold.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "lm_nav/core/rng.h"
#include "lm_nav/core/route_codec.h"
#include "lm_nav/lab/lossy_link.h"
#include "lm_nav_test/error_of.h"
#include "lm_nav_test/random_route.h"

namespace
{
using lm_nav::core::Rng;
using lm_nav::lab::LinkParams;
using lm_nav::lab::sendRoute;

bool sameRoute(const lm_nav::core::PackedRoute& a, const lm_nav::core::PackedRoute& b)
{
  return lm_nav::core::encodeRoute(a) == lm_nav::core::encodeRoute(b);
}

TEST(LossyLink, WithoutLossEveryFrameGoesOnceAndTheRouteArrives)
{
  Rng rng(1);
  const auto route = lm_nav::test::randomRoute(12);
  LinkParams p;
  const auto t = sendRoute(route, p, rng);
  ASSERT_TRUE(t.route.has_value());
  EXPECT_TRUE(sameRoute(*t.route, route));
  EXPECT_EQ(t.sent, t.frames);
  EXPECT_EQ(t.lost + t.damaged + t.acks_lost, 0);
  const size_t bytes = lm_nav::core::encodeRoute(route).size();
  EXPECT_EQ(t.frames, static_cast<int>((bytes + p.frame_payload - 1) / p.frame_payload));
  EXPECT_EQ(t.bytes_on_air, bytes + static_cast<size_t>(t.frames) * lm_nav::lab::kFrameOverhead);
  p.frame_payload = 1;  // one byte a frame: the most frames a message has
  const auto tiny = sendRoute(route, p, rng);
  ASSERT_TRUE(tiny.route.has_value());
  EXPECT_EQ(tiny.frames, static_cast<int>(bytes));
}

TEST(LossyLink, WithTotalLossNothingArrivesAndTheSenderGivesUpAfterItsTries)
{
  Rng rng(2);
  LinkParams p;
  p.loss = 1.0;
  p.max_tries = 7;
  const auto t = sendRoute(lm_nav::test::randomRoute(3), p, rng);
  EXPECT_FALSE(t.route.has_value());
  EXPECT_TRUE(t.given_up);
  EXPECT_EQ(t.sent, 7) << "the first frame, seven times";
  EXPECT_EQ(t.lost + t.damaged, 7);
  EXPECT_EQ(t.damaged_refused, t.damaged) << "every damaged frame is refused by its CRC";
}

TEST(LossyLink, ADamagedRouteIsNeverTakenAndDeliveryIsWhatTheFramesPredict)
{
  for (double loss : {0.1, 0.3, 0.5})
  {
    Rng rng(static_cast<uint64_t>(loss * 1000));
    LinkParams p;
    p.loss = loss;
    p.max_tries = 4;
    int delivered = 0, wrong = 0, damaged = 0, refused = 0, transfers = 0;
    double expected = 0.0;
    for (int i = 0; i < 1500; ++i)
    {
      const auto route = lm_nav::test::randomRoute(static_cast<uint64_t>(i) + 1);
      const auto t = sendRoute(route, p, rng);
      ++transfers;
      delivered += t.route.has_value();
      wrong += t.route.has_value() && !sameRoute(*t.route, route);
      damaged += t.damaged;
      refused += t.damaged_refused;
      EXPECT_FALSE(t.route_refused) << "a frame's CRC already refuses what the route's would";
      // A frame gets through a try when it arrives intact; the sender moves on when its
      // acknowledgement does too. The receiver has the route when the last frame arrived.
      const double arrive = 1.0 - loss;
      const double acked = arrive * (1.0 - loss);
      const double frame_done = 1.0 - std::pow(1.0 - acked, p.max_tries);
      // The sender goes on sending the last frame until it is acknowledged: one arrival is enough.
      const double last_arrives = 1.0 - std::pow(1.0 - arrive, p.max_tries);
      expected += std::pow(frame_done, t.frames - 1) * last_arrives;
    }
    EXPECT_EQ(wrong, 0) << "loss " << loss;
    EXPECT_EQ(refused, damaged) << "loss " << loss << ": every damaged frame refused";
    EXPECT_GT(damaged, 100) << "loss " << loss;
    const double rate = static_cast<double>(delivered) / transfers;
    const double predicted = expected / transfers;
    // Within 4 standard errors of the prediction.
    EXPECT_NEAR(rate, predicted, 4.0 * std::sqrt(predicted * (1.0 - predicted) / transfers) + 1e-3) << "loss " << loss;
    std::printf("loss %.1f: %.3f delivered (predicted %.3f), %d damaged frames all refused\n", loss, rate, predicted,
                damaged);
  }
}

TEST(LossyLink, TheSameSeedGivesTheSameTransferAndBadParametersAreRefused)
{
  Rng a(9), b(9);
  LinkParams p;
  p.loss = 0.4;
  const auto route = lm_nav::test::randomRoute(10);
  const auto ta = sendRoute(route, p, a);
  const auto tb = sendRoute(route, p, b);
  EXPECT_EQ(ta.sent, tb.sent);
  EXPECT_EQ(ta.damaged, tb.damaged);
  EXPECT_EQ(ta.route.has_value(), tb.route.has_value());
  using lm_nav::test::errorOf;
  p.loss = 1.5;
  EXPECT_EQ(errorOf<std::invalid_argument>([&] { p.validate(); }), "parameter 'loss' = 1.5: must be in [0, 1]");
  p.loss = 0.0;
  p.frame_payload = 0;
  EXPECT_EQ(errorOf<std::invalid_argument>([&] { p.validate(); }),
            "parameter 'frame_payload' = 0: must be in 1..65535");
  p.frame_payload = 32;
  p.max_tries = 0;
  EXPECT_EQ(errorOf<std::invalid_argument>([&] { p.validate(); }), "parameter 'max_tries' = 0: must be in 1..1000");
}
}  // namespace
