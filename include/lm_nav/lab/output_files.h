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
namespace lab
{
/// A set of output files written together, all or none. add() and makeFolder() check a name
/// (its folder exists or is one of the set's; not a folder or a socket; not named twice) and keep
/// the content; nothing is written until commit(). commit() makes the folders, writes every file
/// to a temporary beside its name and links each old file to a second name; then it writes the
/// outputs that cannot be renamed over (a device, a FIFO) in place, renames the temporaries over
/// the names and writes standard output. A failure at any step puts every old file back and
/// removes every new file and folder, so the set is either wholly in or as it was; the signals
/// that end a run wait until the commit is over. A symbolic link is written through (its target
/// is replaced, the link kept). Every failure throws std::runtime_error("PATH: what went wrong").
class OutputFiles
{
public:
  OutputFiles() = default;
  OutputFiles(const OutputFiles&) = delete;
  OutputFiles& operator=(const OutputFiles&) = delete;
  ~OutputFiles();

  /// The folder `path` (its parent must exist) unless it is one already; made by commit().
  void makeFolder(const std::string& path);
  void add(const std::string& path, const std::string& bytes);
  /// Removes the regular file `path` with the commit, if it is there: an output of an earlier run
  /// that this one does not make, which would be read as this run's.
  void removeStale(const std::string& path);
  void commit();
  /// As commit(), writing `stdout_text` to standard output once every file is in (a failure to
  /// write it puts the old files back too).
  void commit(const std::string& stdout_text);
  /// Forgets every staged output; nothing named is touched.
  void discard();

private:
  enum class Kind
  {
    Replace,
    InPlace,
    Remove
  };
  struct Pending
  {
    std::string path;  ///< where the content goes (a symbolic link's target)
    std::string key;   ///< the name with its folder resolved: one output per name
    std::string bytes;
    Kind kind = Kind::Replace;
    bool existed = false;  ///< an old file was there at commit
    bool swapped = false;  ///< renamed in (or removed); undone by rollBack()
    std::string temp;      ///< the new content beside the name, during commit
    std::string backup;    ///< the old file's second name, during commit
  };

  void stage(const std::string& path, const std::string& bytes, Kind kind);
  bool isPendingFolder(const std::string& path) const;
  void prepare();
  void writeTemp(Pending& p, unsigned mask);
  void writeInPlace();
  void swapIn();
  void commitWith(const std::string* stdout_text);
  void rollBack();

  std::vector<Pending> pending_;
  std::vector<std::string> folders_;  ///< to be made by commit()
  std::vector<std::string> made_;     ///< made by this commit, removed again by rollBack()
};

/// `path` without its trailing slashes ("out/" is "out"; "/" stays "/"): how a folder is named.
std::string trimSlashes(std::string path);

/// Writes all of `text` to standard output and flushes it; throws std::runtime_error("write error
/// on standard output: ...") when any byte could not be written.
void writeStdout(const std::string& text);

/// The image as PNG file content.
std::string encodePng(const cv::Mat& image);

}  // namespace lab
}  // namespace lm_nav

#endif  // LM_NAV_LAB_OUTPUT_FILES_H
