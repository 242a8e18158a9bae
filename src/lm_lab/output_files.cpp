#include "lm_nav/lab/output_files.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace lm_nav
{
namespace core
{
namespace
{
[[noreturn]] void fail(const std::string& path, const std::string& what, int err)
{
  throw std::runtime_error(path + ": " + what + (err ? std::string(": ") + std::strerror(err) : ""));
}

/// Writes all of `bytes` to `fd`; the errno of the failure, or 0.
int writeAll(int fd, const std::string& bytes)
{
  size_t done = 0;
  while (done < bytes.size())
  {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR)
      continue;
    if (n <= 0)
      return n < 0 ? errno : EIO;
    done += static_cast<size_t>(n);
  }
  return 0;
}

}  // namespace

OutputFiles::~OutputFiles()
{
  discard();
}

void OutputFiles::makeFolder(const std::string& path)
{
  struct stat st;
  if (::stat(path.c_str(), &st) == 0)
  {
    if (!S_ISDIR(st.st_mode))
      fail(path, "exists and is not a folder", 0);
    return;
  }
  if (::mkdir(path.c_str(), 0777) != 0)
    fail(path, "cannot make the folder", errno);
  made_folders_.push_back(path);
}

void OutputFiles::add(const std::string& path, const std::string& bytes)
{
  if (path.empty())
    fail("''", "an empty file name", 0);
  std::string target = path;
  struct stat st;
  if (::lstat(path.c_str(), &st) == 0 && S_ISLNK(st.st_mode))
  {
    // Written through: the link stays, what it points to gets the content.
    char resolved[PATH_MAX];
    if (!::realpath(path.c_str(), resolved))
      fail(path, "a symbolic link that cannot be followed", errno);
    target = resolved;
  }
  Pending p{target, "", bytes};
  if (::stat(target.c_str(), &st) == 0)
  {
    if (S_ISDIR(st.st_mode))
      fail(path, "is a folder, not a file", 0);
    if (S_ISSOCK(st.st_mode))
      fail(path, "is a socket, not a file", 0);
    if (!S_ISREG(st.st_mode))
    {
      pending_.push_back(p);  // a device or a FIFO: never renamed over, written in place
      return;
    }
  }
  else if (errno != ENOENT)
  {
    fail(path, "cannot write the file", errno);
  }
  std::string temp = target + ".tmp.XXXXXX";
  const int fd = ::mkstemp(temp.data());
  if (fd < 0)
    fail(path, "cannot write the file", errno);
  const mode_t mask = ::umask(0);
  ::umask(mask);
  // A file keeps its permissions; a new one gets the usual ones.
  const mode_t mode = ::stat(target.c_str(), &st) == 0 ? (st.st_mode & 07777) : (0666 & ~mask);
  int err = writeAll(fd, bytes);
  if (!err && ::fchmod(fd, mode) != 0)
    err = errno;
  if (::close(fd) != 0 && !err)
    err = errno;
  if (err)
  {
    ::unlink(temp.c_str());
    fail(path, "write failed", err);
  }
  p.temp = temp;
  pending_.push_back(p);
}

void OutputFiles::writeInPlace()
{
  for (const Pending& p : pending_)
  {
    if (!p.temp.empty())
      continue;
    const int fd = ::open(p.path.c_str(), O_WRONLY | O_TRUNC);
    if (fd < 0)
    {
      const int err = errno;
      discard();
      fail(p.path, "cannot write the file", err);
    }
    int err = writeAll(fd, p.bytes);
    if (::close(fd) != 0 && !err)
      err = errno;
    if (err)
    {
      discard();
      fail(p.path, "write failed", err);
    }
  }
}

void OutputFiles::commit()
{
  commitWith(nullptr);
}

void OutputFiles::commit(const std::string& stdout_text)
{
  commitWith(&stdout_text);
}

void OutputFiles::commitWith(const std::string* stdout_text)
{
  // In place first: those cannot be undone, but stdout and the renames still can be held back.
  writeInPlace();
  try
  {
    if (stdout_text)
      writeStdout(*stdout_text);
  }
  catch (...)
  {
    discard();
    throw;
  }
  for (size_t i = 0; i < pending_.size(); ++i)
  {
    const Pending& p = pending_[i];
    if (p.temp.empty())
      continue;
    if (std::rename(p.temp.c_str(), p.path.c_str()) != 0)
    {
      const int err = errno;
      discard();
      fail(p.path, "cannot replace the file", err);
    }
    pending_[i].temp.clear();
  }
  pending_.clear();
  made_folders_.clear();
}

void OutputFiles::discard()
{
  for (const Pending& p : pending_)
  {
    if (!p.temp.empty())
      ::unlink(p.temp.c_str());
  }
  pending_.clear();
  for (auto it = made_folders_.rbegin(); it != made_folders_.rend(); ++it)
    ::rmdir(it->c_str());  // only when empty: a file committed before stays
  made_folders_.clear();
}

void writeStdout(const std::string& text)
{
  if ((!text.empty() && std::fwrite(text.data(), 1, text.size(), stdout) != text.size()) || std::fflush(stdout) != 0)
  {
    const int err = errno;
    std::clearerr(stdout);
    throw std::runtime_error(std::string("write error on standard output: ") + std::strerror(err));
  }
}

std::string encodePng(const cv::Mat& image)
{
  std::vector<uint8_t> buf;
  try
  {
    if (!cv::imencode(".png", image, buf))
      throw std::runtime_error("cannot encode PNG");
  }
  catch (const cv::Exception& e)
  {
    throw std::runtime_error(std::string("cannot encode PNG: ") + e.what());
  }
  return std::string(buf.begin(), buf.end());
}

}  // namespace core
}  // namespace lm_nav
