// Durable route storage: one bag file per route in a directory, written atomically (a temporary
// file, synced, renamed, the directory synced), so that a crash loses nothing that was acknowledged
// and leaves no half file that is not cleaned up at the next start. Idempotent by the route's id
// (the scout gives each route its own): a route sent again (relatched, or retried after a crash) is
// stored once. Files are named route_N.bag by arrival, N without a digit limit.
#ifndef LM_NAV_ROUTE_STORE_ROUTE_ARCHIVE_H
#define LM_NAV_ROUTE_STORE_ROUTE_ARCHIVE_H

#include <cstdint>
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
  /// read is reported in problems() and left where it is. A leftover temporary file (a write the
  /// store did not finish) is completed when it holds a whole route not stored yet, else removed;
  /// each is reported in recovery().
  explicit RouteArchive(const std::string& directory);

  /// Checks the route (conversions::fromMsg); unless a route with its id is stored already (then
  /// `*already` is set and that one is returned), writes it durably as the next file (route_0001.bag,
  /// ..., route_10000.bag), a route without an id getting the file's name as its id. Returns the
  /// stored copy. Throws
  /// MessageError for a malformed route, std::runtime_error naming the file when it cannot be
  /// written.
  PackedRoute add(PackedRoute route, bool* already = nullptr);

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
  const std::vector<std::string>& recovery() const
  {
    return recovery_;
  }
  std::string pathOf(const std::string& id) const;

  /// The bag topic routes are stored under.
  static constexpr const char* kTopic = "route";

private:
  /// Reads the route of a bag file; throws naming the file.
  static PackedRoute readRoute(const std::string& path);
  void keep(const PackedRoute& route, uint64_t number);
  std::string fileOf(uint64_t number) const;
  void recover(const std::string& part);

  std::string directory_;
  std::map<std::string, PackedRoute> routes_;
  std::map<std::string, uint64_t> numbers_;  ///< id -> its file's number
  std::string latest_;
  uint64_t next_number_ = 1;
  std::vector<std::string> problems_;
  std::vector<std::string> recovery_;
};

}  // namespace lm_nav

#endif  // LM_NAV_ROUTE_STORE_ROUTE_ARCHIVE_H
