// Behaviour pins: a small seeded batch and a few generated worlds of each kind must come out byte
// for byte as stored. Optimisations leave them unchanged; a deliberate behaviour change replaces
// the fixtures (the test writes the actual output beside its message) and says so in its commit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "lm_nav/lab/generator.h"
#include "lm_nav/lab/world_io.h"
#include "lm_nav_test/run_tool.h"

namespace
{
const std::string kBin = LM_NAV_BIN_DIR;
const std::string kPin = std::string(LM_NAV_TEST_FIXTURES) + "/pin";

/// FNV-1a, 64 bits: a short, stable fingerprint of a world's full text.
uint64_t fnv1a(const std::string& text)
{
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text)
  {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

/// Compares `actual` with the stored fixture; on a difference, writes `actual` to the temporary
/// folder so a deliberate change can be reviewed and copied over.
void expectPinned(const std::string& fixture, const std::string& actual)
{
  const std::string stored = lm_nav::test::slurp(kPin + "/" + fixture);
  if (stored == actual)
    return;
  const std::string out = lm_nav::test::processTempDir() + "actual_" + fixture;
  std::ofstream(out) << actual;
  ADD_FAILURE() << "output differs from test/fixtures/pin/" << fixture << " (" << stored.size() << " vs "
                << actual.size() << " bytes); actual output written to " << out;
}

TEST(Pin, ExperimentTrialsCsvIsUnchanged)
{
  // 12 trials of each of the four kinds, both topologies (mixed), homing on (the default).
  const std::string dir = lm_nav::test::processTempDir() + "lm_pin_experiment";
  const auto r =
      lm_nav::test::runTool(kBin + "/lm_experiment", "--trials 12 --seed 1 --jobs 2 --quiet --out '" + dir + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string csv = lm_nav::test::slurp(dir + "/trials.csv");
  ASSERT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 4 * 12);
  expectPinned("trials.csv", csv);
}

TEST(Pin, GeneratedWorldsAreUnchanged)
{
  // Five seeds of every kind on both topologies: each line names the world and the hash of its
  // full YAML text (landmarks, obstacles, home, target).
  std::ostringstream lines;
  for (const char* topology : {"bounded", "torus"})
  {
    for (const char* kind : {"obstacles=no,landmarks=regular", "obstacles=no,landmarks=irregular",
                             "obstacles=yes,landmarks=regular", "obstacles=yes,landmarks=irregular"})
    {
      lm_nav::lab::GeneratorParams p;
      const std::string spec = std::string(kind) + ",topology=" + topology;
      lm_nav::lab::applyGeneratorSpec(p, spec);
      for (uint64_t seed = 1; seed <= 5; ++seed)
      {
        lm_nav::core::Rng rng(seed);
        const lm_nav::core::World w = lm_nav::lab::generateWorld(p, rng);
        char hash[20];
        std::snprintf(hash, sizeof(hash), "%016llx",
                      static_cast<unsigned long long>(fnv1a(lm_nav::lab::worldToYaml(w))));
        lines << spec << " seed " << seed << " landmarks " << w.landmarks().size() << " obstacle_cells "
              << w.obstacleCellCount() << " " << hash << "\n";
      }
    }
  }
  expectPinned("worlds.txt", lines.str());
}

}  // namespace
