// OutputFiles: all outputs or none; never renaming over anything but a regular file. Also the
// checked integer parsers every number read from text goes through.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <linux/fs.h>
#include <sys/ioctl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>

#include "lm_nav/core/param_text.h"
#include "lm_nav/lab/output_files.h"
#include "lm_nav_test/error_of.h"
#include "lm_nav_test/run_tool.h"

namespace
{
using lm_nav::lab::OutputFiles;
using lm_nav::test::slurp;

std::string freshDir(const std::string& name)
{
  const std::string dir = lm_nav::test::processTempDir() + name;
  std::system(("rm -rf '" + dir + "'").c_str());
  EXPECT_EQ(mkdir(dir.c_str(), 0755), 0);
  return dir + "/";
}

bool exists(const std::string& path)
{
  struct stat st;
  return lstat(path.c_str(), &st) == 0;
}

int entries(const std::string& dir)
{
  const std::string out = lm_nav::test::processTempDir() + "entries.txt";
  std::system(("ls -A '" + dir + "' | wc -l > '" + out + "'").c_str());
  return std::atoi(slurp(out).c_str());
}

TEST(OutputFiles, NothingIsTouchedUntilCommitAndAllAtOnceThen)
{
  const std::string dir = freshDir("outputs_commit");
  std::ofstream(dir + "a.txt") << "old a\n";
  {
    OutputFiles files;
    files.add(dir + "a.txt", "new a\n");
    files.add(dir + "b.txt", "new b\n");
    EXPECT_EQ(slurp(dir + "a.txt"), "old a\n");
    EXPECT_FALSE(exists(dir + "b.txt"));
    files.commit();
  }
  EXPECT_EQ(slurp(dir + "a.txt"), "new a\n");
  EXPECT_EQ(slurp(dir + "b.txt"), "new b\n");
  EXPECT_EQ(entries(dir), 2);  // no temporary left
}

TEST(OutputFiles, AFailureDiscardsEveryOutputAndTheFolderItMade)
{
  const std::string dir = freshDir("outputs_failure");
  std::ofstream(dir + "a.txt") << "old a\n";
  {
    OutputFiles files;
    files.makeFolder(dir + "made");
    files.add(dir + "made/x.txt", "x\n");
    files.add(dir + "a.txt", "new a\n");
    EXPECT_EQ(lm_nav::test::errorOf<std::runtime_error>([&] { files.add(dir + "nodir/c.txt", "c\n"); }),
              dir + "nodir/c.txt: cannot write the file: No such file or directory");
  }  // not committed: the destructor discards
  EXPECT_EQ(slurp(dir + "a.txt"), "old a\n");
  EXPECT_FALSE(exists(dir + "made"));
  EXPECT_EQ(entries(dir), 1);
}

TEST(OutputFiles, ASymlinkIsWrittenThroughAFolderAndAnEmptyNameRefused)
{
  const std::string dir = freshDir("outputs_link");
  std::ofstream(dir + "real.txt") << "old\n";
  ASSERT_EQ(symlink("real.txt", (dir + "link.txt").c_str()), 0);
  ASSERT_EQ(mkdir((dir + "adir").c_str(), 0755), 0);
  OutputFiles files;
  files.add(dir + "link.txt", "new\n");
  EXPECT_EQ(lm_nav::test::errorOf<std::runtime_error>([&] { files.add(dir + "adir", "x"); }),
            dir + "adir: is a folder, not a file");
  EXPECT_EQ(lm_nav::test::errorOf<std::runtime_error>([&] { files.add("", "x"); }), "'': an empty file name");
  files.commit();
  struct stat st;
  ASSERT_EQ(lstat((dir + "link.txt").c_str(), &st), 0);
  EXPECT_TRUE(S_ISLNK(st.st_mode));
  EXPECT_EQ(slurp(dir + "real.txt"), "new\n");
  EXPECT_EQ(entries(dir), 3);
}

TEST(OutputFiles, ADeviceIsWrittenInPlaceAndItsErrorReported)
{
  OutputFiles files;
  files.add("/dev/full", "bytes");
  EXPECT_EQ(lm_nav::test::errorOf<std::runtime_error>([&] { files.commit(); }),
            "/dev/full: write failed: No space left on device");
  OutputFiles null_out;
  null_out.add("/dev/null", "bytes");
  null_out.commit();
  struct stat st;
  ASSERT_EQ(stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
}

/// Sets or clears the file's immutable flag (root only); false when the file system has none.
bool setImmutable(const std::string& path, bool on)
{
  const int fd = open(path.c_str(), O_RDONLY);
  int flags = 0;
  bool ok = fd >= 0 && ioctl(fd, FS_IOC_GETFLAGS, &flags) == 0;
  flags = on ? (flags | FS_IMMUTABLE_FL) : (flags & ~FS_IMMUTABLE_FL);
  ok = ok && ioctl(fd, FS_IOC_SETFLAGS, &flags) == 0;
  if (fd >= 0)
    close(fd);
  return ok;
}

TEST(OutputFiles, AFileThatCannotBeReplacedLeavesEveryOtherAsItWas)
{
  const std::string dir = freshDir("outputs_immutable");
  std::ofstream(dir + "a.txt") << "old a\n";
  std::ofstream(dir + "c.txt") << "old c\n";
  if (!setImmutable(dir + "c.txt", true))
    GTEST_SKIP() << "no immutable files here";
  OutputFiles files;
  files.makeFolder(dir + "made");
  files.add(dir + "made/x.txt", "x\n");
  files.add(dir + "a.txt", "new a\n");
  files.add(dir + "b.txt", "new b\n");
  files.add(dir + "c.txt", "new c\n");
  const std::string error = lm_nav::test::errorOf<std::runtime_error>([&] { files.commit("summary\n"); });
  setImmutable(dir + "c.txt", false);
  EXPECT_EQ(error, dir + "c.txt: cannot replace the file: Operation not permitted");
  EXPECT_EQ(slurp(dir + "a.txt"), "old a\n");
  EXPECT_EQ(slurp(dir + "c.txt"), "old c\n");
  EXPECT_FALSE(exists(dir + "b.txt"));
  EXPECT_FALSE(exists(dir + "made"));
  EXPECT_EQ(entries(dir), 2);  // no temporary, no second name left
}

TEST(OutputFiles, NoFolderIsMadeBeforeTheCommit)
{
  const std::string dir = freshDir("outputs_late_folder");
  {
    OutputFiles files;
    files.makeFolder(dir + "run");
    files.add(dir + "run/a.txt", "a\n");
    EXPECT_FALSE(exists(dir + "run"));  // an interrupted run leaves nothing
    files.commit();
  }
  EXPECT_EQ(slurp(dir + "run/a.txt"), "a\n");
  OutputFiles again;
  again.makeFolder(dir + "run/");  // there already: kept, and not removed by a failure
  again.add(dir + "run/b.txt", "b\n");
  again.discard();
  EXPECT_EQ(entries(dir + "run"), 1);
  EXPECT_EQ(lm_nav::test::errorOf<std::runtime_error>([&] { again.makeFolder(dir + "no/run"); }),
            dir + "no/run: cannot make the folder: No such file or directory");
  EXPECT_EQ(lm_nav::test::errorOf<std::runtime_error>([&] { again.makeFolder(dir + "run/a.txt"); }),
            dir + "run/a.txt: exists and is not a folder");
}

TEST(OutputFiles, OneFileNamedForTwoOutputsIsRefused)
{
  const std::string dir = freshDir("outputs_twice");
  ASSERT_EQ(symlink("a.txt", (dir + "link.txt").c_str()), 0);
  std::ofstream(dir + "a.txt") << "old\n";
  OutputFiles files;
  files.add(dir + "a.txt", "first\n");
  const std::string twice = "named for two outputs (the second would overwrite the first)";
  EXPECT_EQ(lm_nav::test::errorOf<std::runtime_error>([&] { files.add(dir + "./a.txt", "second\n"); }),
            dir + "./a.txt: " + twice);
  EXPECT_EQ(lm_nav::test::errorOf<std::runtime_error>([&] { files.add(dir + "link.txt", "third\n"); }),
            dir + "link.txt: " + twice);
  files.makeFolder(dir + "new");
  files.add(dir + "new/b.txt", "b\n");
  EXPECT_EQ(lm_nav::test::errorOf<std::runtime_error>([&] { files.add(dir + "new/b.txt", "b\n"); }),
            dir + "new/b.txt: " + twice);
  files.commit();
  EXPECT_EQ(slurp(dir + "a.txt"), "first\n");
}

TEST(OutputFiles, AStaleFileGoesWithTheCommitAndStaysOnAFailure)
{
  const std::string dir = freshDir("outputs_stale");
  std::ofstream(dir + "stale.csv") << "old run\n";
  {
    OutputFiles files;
    files.removeStale(dir + "stale.csv");
    EXPECT_FALSE(lm_nav::test::errorOf<std::runtime_error>([&] { files.add(dir + "nodev/x", "x"); }).empty());
  }  // not committed
  {
    OutputFiles files;
    files.removeStale(dir + "stale.csv");
    files.add("/dev/full", "x");
    EXPECT_FALSE(lm_nav::test::errorOf<std::runtime_error>([&] { files.commit(); }).empty());
  }
  EXPECT_EQ(slurp(dir + "stale.csv"), "old run\n");
  OutputFiles files;
  files.removeStale(dir + "stale.csv");
  files.removeStale(dir + "never_there.csv");
  files.add(dir + "report.txt", "new run\n");
  files.commit();
  EXPECT_FALSE(exists(dir + "stale.csv"));
  EXPECT_EQ(entries(dir), 1);
}

TEST(OutputFiles, ANameOf255BytesIsWritten)
{
  const std::string dir = freshDir("outputs_long_name");
  const std::string name = dir + std::string(251, 'n') + ".csv";
  std::ofstream(name) << "old\n";
  OutputFiles files;
  files.add(name, "new\n");
  files.commit();
  EXPECT_EQ(slurp(name), "new\n");
  EXPECT_EQ(entries(dir), 1);
}

TEST(CheckedIntegers, EdgesAndEverythingElseRefused)
{
  using lm_nav::core::parseInt64;
  using lm_nav::core::parseUint64;
  EXPECT_EQ(parseInt64("0"), 0);
  EXPECT_EQ(parseInt64("-9223372036854775808"), INT64_MIN);
  EXPECT_EQ(parseInt64("9223372036854775807"), INT64_MAX);
  EXPECT_EQ(parseInt64("9223372036854775808"), std::nullopt);
  EXPECT_EQ(parseInt64("-9223372036854775809"), std::nullopt);
  EXPECT_EQ(parseUint64("18446744073709551615"), UINT64_MAX);
  EXPECT_EQ(parseUint64("18446744073709551616"), std::nullopt);
  EXPECT_EQ(parseUint64("-1"), std::nullopt);
  for (const char* bad : {"", "-", " 1", "1 ", "+1", "0x10", "1e3", "1.0", "--1", "１"})
  {
    EXPECT_EQ(parseInt64(bad), std::nullopt) << bad;
    EXPECT_EQ(parseUint64(bad), std::nullopt) << bad;
  }
  EXPECT_EQ(lm_nav::core::parseIntIn("4294967306", INT32_MIN, INT32_MAX), std::nullopt);
  EXPECT_EQ(lm_nav::test::errorOf<std::invalid_argument>([] { lm_nav::core::parseIntParam("width", "4294967306"); }),
            "parameter 'width' = '4294967306': expected a 32-bit integer");
}

}  // namespace
