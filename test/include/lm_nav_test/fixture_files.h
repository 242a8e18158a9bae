// The fixture folders' files and their "# expect: " first lines, for the tests that read every
// invalid fixture of a format.
#ifndef LM_NAV_TEST_FIXTURE_FILES_H
#define LM_NAV_TEST_FIXTURE_FILES_H

#include <dirent.h>

#include <algorithm>
#include <fstream>
#include <string>
#include <vector>

namespace lm_nav
{
namespace test
{
/// The files of `dir` whose names end in `ext` (".csv"), sorted.
inline std::vector<std::string> listFiles(const std::string& dir, const std::string& ext)
{
  std::vector<std::string> out;
  if (DIR* d = opendir(dir.c_str()))
  {
    while (dirent* e = readdir(d))
    {
      const std::string n = e->d_name;
      if (n.size() > ext.size() && n.compare(n.size() - ext.size(), ext.size(), ext) == 0)
        out.push_back(dir + "/" + n);
    }
    closedir(d);
  }
  std::sort(out.begin(), out.end());
  return out;
}

/// The .yaml files of `dir`, sorted.
inline std::vector<std::string> listYaml(const std::string& dir)
{
  return listFiles(dir, ".yaml");
}

/// What a fixture's first line, "# expect: MESSAGE", says its error is; "" without one.
inline std::string expectedMessage(const std::string& path)
{
  std::ifstream in(path);
  std::string first;
  std::getline(in, first);
  const std::string tag = "# expect: ";
  return first.compare(0, tag.size(), tag) == 0 ? first.substr(tag.size()) : "";
}

}  // namespace test
}  // namespace lm_nav

#endif  // LM_NAV_TEST_FIXTURE_FILES_H
