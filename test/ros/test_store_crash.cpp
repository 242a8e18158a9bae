// Runs inside store_crash.test: a short run of scripts/store_crash_test.sh (its own master).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <memory>
#include <string>

namespace
{
TEST(StoreCrash, NothingAcknowledgedIsLostOrDuplicatedAcrossKills)
{
  const std::string cmd = "LM_NAV_BIN='" + std::string(LM_NAV_BIN_DIR) + "' timeout 100 bash '" +
                          std::string(LM_NAV_SCRIPTS_DIR) + "/store_crash_test.sh' --kills 4 --writers 3 --colony 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> p(popen(cmd.c_str(), "r"), pclose);
  ASSERT_NE(p, nullptr);
  std::string out;
  char buf[4096];
  while (size_t n = fread(buf, 1, sizeof(buf), p.get()))
    out.append(buf, n);
  const int rc = pclose(p.release());
  EXPECT_EQ(WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, 0) << out;
  EXPECT_NE(out.find("store_crash_test: 4 kills, 3 writers, acknowledged "), std::string::npos) << out;
  EXPECT_NE(out.find(", lost 0, duplicated 0;"), std::string::npos) << out;
  EXPECT_NE(out.find("left 0"), std::string::npos) << out;
  EXPECT_EQ(out.find("acknowledged 0,"), std::string::npos) << "nothing was stored at all:\n" << out;
  // A colony run stored through the store meanwhile: every route it was told is on disk is there.
  const size_t colony = out.find("store_crash_test: the colony's routes: acknowledged ");
  ASSERT_NE(colony, std::string::npos) << out;
  int acked = -1, on_disk = -2;
  ASSERT_EQ(std::sscanf(out.c_str() + colony, "store_crash_test: the colony's routes: acknowledged %d, on disk %d",
                        &acked, &on_disk),
            2)
      << out;
  EXPECT_GT(acked, 0) << out;
  EXPECT_GE(on_disk, acked) << out;  // one more when the run stopped between a write and its answer
}
}  // namespace

int main(int argc, char** argv)
{
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
