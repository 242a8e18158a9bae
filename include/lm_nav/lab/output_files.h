// Outputs committed all at once: every file is prepared before any is replaced, so a failure leaves
// nothing half-written behind.
#ifndef LM_NAV_LAB_OUTPUT_FILES_H
#define LM_NAV_LAB_OUTPUT_FILES_H

#include <string>
#include <vector>

namespace cv
{
class Mat;
}

namespace lm_nav
{
namespace core
{
/// A set of output files written together. add() writes each regular file's new content to a
/// temporary file beside it; commit() writes the outputs that cannot be renamed over (a device, a
/// FIFO) in place, then standard output, then renames the temporaries over their names. A symbolic
/// link is written through (its target is replaced, the link kept); a folder or a socket is
/// refused. Until commit() succeeds nothing named is touched; whatever is not committed is removed
/// (also by the destructor). Every failure throws std::runtime_error("PATH: what went wrong").
class OutputFiles
{
public:
  OutputFiles() = default;
  OutputFiles(const OutputFiles&) = delete;
  OutputFiles& operator=(const OutputFiles&) = delete;
  ~OutputFiles();

  /// Makes the folder `path` (its parent must exist) unless it is one already; removed again by
  /// discard() when this set made it and it is empty.
  void makeFolder(const std::string& path);
  void add(const std::string& path, const std::string& bytes);
  void commit();
  /// As commit(), writing `stdout_text` to standard output after the in-place outputs and before
  /// the renames.
  void commit(const std::string& stdout_text);
  void discard();

private:
  void writeInPlace();
  void commitWith(const std::string* stdout_text);

  struct Pending
  {
    std::string path;  ///< where the content goes (a symbolic link's target)
    std::string temp;  ///< the temporary file beside it; empty when written in place
    std::string bytes;
  };
  std::vector<Pending> pending_;
  std::vector<std::string> made_folders_;
};

/// Writes all of `text` to standard output and flushes it; throws std::runtime_error("write error
/// on standard output: ...") when any byte could not be written.
void writeStdout(const std::string& text);

/// The image as PNG file content.
std::string encodePng(const cv::Mat& image);

}  // namespace core
}  // namespace lm_nav

#endif  // LM_NAV_LAB_OUTPUT_FILES_H
