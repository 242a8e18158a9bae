#include "lm_nav/lab/output_files.h"

#include <fcntl.h>
#include <signal.h>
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
namespace lab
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

std::string parentOf(const std::string& path)
{
  const size_t slash = path.find_last_of('/');
  if (slash == std::string::npos)
    return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

/// A name beside `path` that is free now; short, so that a name of 255 bytes still has one.
std::string freeNameBeside(const std::string& path, const char* stem)
{
  std::string name = parentOf(path) + "/" + stem + "XXXXXX";
  const int fd = ::mkstemp(name.data());
  if (fd < 0)
    fail(path, "cannot write the file", errno);
  ::close(fd);
  return name;
}

/// Holds back the signals that end a run (interrupt, terminate, hang-up, quit, broken pipe)
/// while a commit is under way: one that comes is delivered once the commit or its rollback is
/// complete, so it never leaves half a set or a temporary behind.
class SignalHold
{
public:
  SignalHold()
  {
    sigset_t set;
    sigemptyset(&set);
    for (int s : {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE})
      sigaddset(&set, s);
    pthread_sigmask(SIG_BLOCK, &set, &old_);
  }
  ~SignalHold()
  {
    pthread_sigmask(SIG_SETMASK, &old_, nullptr);
  }
  SignalHold(const SignalHold&) = delete;
  SignalHold& operator=(const SignalHold&) = delete;

private:
  sigset_t old_;
};

}  // namespace

OutputFiles::~OutputFiles()
{
  rollBack();
}

void OutputFiles::makeFolder(const std::string& path)
{
  if (path.empty())
    fail("''", "an empty folder name", 0);
  struct stat st;
  if (::stat(path.c_str(), &st) == 0)
  {
    if (!S_ISDIR(st.st_mode))
      fail(path, "exists and is not a folder", 0);
    return;
  }
  const std::string parent = parentOf(trimSlashes(path));
  if (::stat(parent.c_str(), &st) != 0)
    fail(path, "cannot make the folder", errno);
  if (!S_ISDIR(st.st_mode))
    fail(path, "cannot make the folder", ENOTDIR);
  folders_.push_back(trimSlashes(path));
}

bool OutputFiles::isPendingFolder(const std::string& path) const
{
  for (const std::string& f : folders_)
  {
    if (f == trimSlashes(path))
      return true;
  }
  return false;
}

void OutputFiles::add(const std::string& path, const std::string& bytes)
{
  stage(path, bytes, Kind::Replace);
}

void OutputFiles::removeStale(const std::string& path)
{
  struct stat st;
  if (::lstat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode))
    stage(path, "", Kind::Remove);
}

void OutputFiles::stage(const std::string& path, const std::string& bytes, Kind kind)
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
  Pending p;
  p.path = target;
  p.bytes = bytes;
  p.kind = kind;
  if (::stat(target.c_str(), &st) == 0)
  {
    if (S_ISDIR(st.st_mode))
      fail(path, "is a folder, not a file", 0);
    if (S_ISSOCK(st.st_mode))
      fail(path, "is a socket, not a file", 0);
    if (!S_ISREG(st.st_mode))
      p.kind = Kind::InPlace;  // a device or a FIFO: never renamed over, written in place
  }
  else if (errno != ENOENT)
  {
    fail(path, "cannot write the file", errno);
  }
  const std::string parent = parentOf(target);
  char resolved[PATH_MAX];
  if (::realpath(parent.c_str(), resolved))
  {
    if (::stat(resolved, &st) != 0 || !S_ISDIR(st.st_mode))
      fail(path, "cannot write the file", ENOTDIR);
    p.key = std::string(resolved) + "/" + target.substr(target.find_last_of('/') + 1);
  }
  else if (isPendingFolder(parent))
  {
    p.key = target;
  }
  else
  {
    fail(path, "cannot write the file", errno);
  }
  for (const Pending& other : pending_)
  {
    if (other.key == p.key)
      fail(path, "named for two outputs (the second would overwrite the first)", 0);
  }
  pending_.push_back(std::move(p));
}

void OutputFiles::prepare()
{
  for (const std::string& f : folders_)
  {
    if (::mkdir(f.c_str(), 0777) == 0)
      made_.push_back(f);
    else if (errno != EEXIST)
      fail(f, "cannot make the folder", errno);
  }
  const mode_t mask = ::umask(0);
  ::umask(mask);
  for (Pending& p : pending_)
  {
    if (p.kind == Kind::Replace)
      writeTemp(p, mask);
    // The old file is kept under a second name until the whole set is in: a failure puts it
    // back. Linking also finds a file that cannot be replaced (immutable) before anything is.
    struct stat st;
    p.existed = p.kind != Kind::InPlace && ::stat(p.path.c_str(), &st) == 0;
    if (p.existed)
    {
      p.backup = freeNameBeside(p.path, ".lm_nav_old.");
      ::unlink(p.backup.c_str());
      if (::link(p.path.c_str(), p.backup.c_str()) != 0)
      {
        const int err = errno;
        p.backup.clear();
        fail(p.path, p.kind == Kind::Remove ? "cannot remove the stale file" : "cannot replace the file", err);
      }
    }
  }
}

void OutputFiles::writeTemp(Pending& p, unsigned mask)
{
  p.temp = freeNameBeside(p.path, ".lm_nav.");
  const int fd = ::open(p.temp.c_str(), O_WRONLY | O_TRUNC);
  if (fd < 0)
    fail(p.path, "cannot write the file", errno);
  struct stat st;
  // A file keeps its permissions; a new one gets the usual ones.
  const mode_t mode = ::stat(p.path.c_str(), &st) == 0 ? (st.st_mode & 07777) : (0666 & ~mask);
  int err = writeAll(fd, p.bytes);
  if (!err && ::fchmod(fd, mode) != 0)
    err = errno;
  if (::close(fd) != 0 && !err)
    err = errno;
  if (err)
    fail(p.path, "write failed", err);
}

void OutputFiles::writeInPlace()
{
  for (const Pending& p : pending_)
  {
    if (p.kind != Kind::InPlace)
      continue;
    const int fd = ::open(p.path.c_str(), O_WRONLY | O_TRUNC);
    if (fd < 0)
      fail(p.path, "cannot write the file", errno);
    int err = writeAll(fd, p.bytes);
    if (::close(fd) != 0 && !err)
      err = errno;
    if (err)
      fail(p.path, "write failed", err);
  }
}

void OutputFiles::swapIn()
{
  for (Pending& p : pending_)
  {
    if (p.kind == Kind::Replace && std::rename(p.temp.c_str(), p.path.c_str()) != 0)
      fail(p.path, "cannot replace the file", errno);
    if (p.kind == Kind::Remove && p.existed && ::unlink(p.path.c_str()) != 0)
      fail(p.path, "cannot remove the stale file", errno);
    if (p.kind != Kind::InPlace)
    {
      p.temp.clear();
      p.swapped = true;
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
  SignalHold hold;
  try
  {
    // Everything that can fail and be undone first; the outputs written in place (a device, a
    // FIFO) cannot be undone, so they come once every file is ready; standard output last, so
    // that the summary is printed only for a set that is in.
    prepare();
    writeInPlace();
    swapIn();
    if (stdout_text)
      writeStdout(*stdout_text);
  }
  catch (...)
  {
    rollBack();
    throw;
  }
  for (const Pending& p : pending_)
  {
    if (!p.backup.empty())
      ::unlink(p.backup.c_str());
  }
  pending_.clear();
  folders_.clear();
  made_.clear();
}

void OutputFiles::discard()
{
  rollBack();
}

void OutputFiles::rollBack()
{
  for (auto it = pending_.rbegin(); it != pending_.rend(); ++it)
  {
    if (it->swapped)
    {
      // Put the old file back, or take away the new one.
      if (!it->backup.empty())
        std::rename(it->backup.c_str(), it->path.c_str());
      else
        ::unlink(it->path.c_str());
      it->backup.clear();
    }
    if (!it->temp.empty())
      ::unlink(it->temp.c_str());
    if (!it->backup.empty())
      ::unlink(it->backup.c_str());
  }
  pending_.clear();
  for (auto it = made_.rbegin(); it != made_.rend(); ++it)
    ::rmdir(it->c_str());  // only when empty: what was in it before stays
  made_.clear();
  folders_.clear();
}
std::string trimSlashes(std::string path)
{
  while (path.size() > 1 && path.back() == '/')
    path.pop_back();
  return path;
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

}  // namespace lab
}  // namespace lm_nav
