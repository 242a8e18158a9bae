// Durable route storage: one bag file per route in a directory, written atomically (a temporary
// file, then rename), so that a crash loses nothing that was acknowledged and leaves no half file.
#ifndef LM_NAV_ROUTE_STORE_ROUTE_ARCHIVE_H
#define LM_NAV_ROUTE_STORE_ROUTE_ARCHIVE_H

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "lm_nav/PackedRoute.h"

namespace lm_nav
{
class RouteArchive
{
public:
  /// Creates the directory if needed and loads every route already in it. A file that cannot be
  /// read is reported in problems() and left where it is.
  explicit RouteArchive(const std::string& directory);

  /// Checks the route (conversions::fromMsg), gives it the next id ("route_0001", ...) and writes
  /// it. Returns the stored copy. Throws MessageError for a malformed route, std::runtime_error
  /// naming the file when it cannot be written.
  PackedRoute add(PackedRoute route);

  /// By id; an empty id gives the latest.
  std::optional<PackedRoute> get(const std::string& id) const;
  size_t size() const
  {
    return routes_.size();
  }
  const std::vector<std::string>& problems() const
  {
    return problems_;
  }
  std::string pathOf(const std::string& id) const;

  /// The bag topic routes are stored under.
  static constexpr const char* kTopic = "route";

private:
  std::string directory_;
  std::map<std::string, PackedRoute> routes_;
  std::string latest_;
  int next_number_ = 1;
  std::vector<std::string> problems_;
};

}  // namespace lm_nav

#endif  // LM_NAV_ROUTE_STORE_ROUTE_ARCHIVE_H
