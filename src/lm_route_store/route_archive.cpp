#include "route_archive.h"

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "lm_nav/core/param_text.h"
#include "lm_nav/ros/conversions.h"

namespace lm_nav
{
namespace
{
constexpr const char* kPart = ".part";

bool endsWith(const std::string& s, const std::string& tail)
{
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

/// "route_0042.bag" -> 42, "route_10000.bag.part" -> 10000, anything else -> 0.
uint64_t numberOf(const std::string& file)
{
  const std::string prefix = "route_";
  const size_t end = file.find('.');
  if (end == std::string::npos || end <= prefix.size() || end > prefix.size() + 18 ||
      file.compare(0, prefix.size(), prefix) != 0)
    return 0;
  uint64_t n = 0;
  for (size_t i = prefix.size(); i < end; ++i)
  {
    if (file[i] < '0' || file[i] > '9')
      return 0;
    n = n * 10 + static_cast<uint64_t>(file[i] - '0');
  }
  return n;
}

void makeDirectories(const std::string& dir)
{
  std::string path;
  for (size_t i = 0; i <= dir.size(); ++i)
  {
    if (i == dir.size() || dir[i] == '/')
    {
      if (!path.empty() && mkdir(path.c_str(), 0755) != 0 && errno != EEXIST)
        throw std::runtime_error(path + ": cannot create the directory: " + std::strerror(errno));
    }
    if (i < dir.size())
      path += dir[i];
  }
}

/// fsync of a file or a directory: what is acknowledged must survive a power cut, not just a crash.
void sync(const std::string& path, bool directory)
{
  const int fd = open(path.c_str(), directory ? (O_RDONLY | O_DIRECTORY) : O_RDONLY);
  if (fd < 0)
    throw std::runtime_error(path + ": cannot open to sync: " + std::strerror(errno));
  const int rc = fsync(fd);
  const int err = errno;
  close(fd);
  if (rc != 0)
    throw std::runtime_error(path + ": cannot sync: " + std::strerror(err));
}

std::vector<std::string> filesEndingWith(const std::string& dir, const std::string& tail)
{
  DIR* d = opendir(dir.c_str());
  if (!d)
    throw std::runtime_error(dir + ": cannot read the directory: " + std::strerror(errno));
  std::vector<std::string> files;
  while (dirent* e = readdir(d))
  {
    const std::string name = e->d_name;
    if (endsWith(name, tail))
      files.push_back(name);
  }
  closedir(d);
  std::sort(files.begin(), files.end());
  return files;
}
}  // namespace

RouteArchive::RouteArchive(const std::string& directory) : directory_(directory)
{
  if (directory_.empty())
    throw std::invalid_argument(core::paramName("~directory") + " is empty");
  makeDirectories(directory_);
  for (const std::string& name : filesEndingWith(directory_, ".bag"))
  {
    const std::string path = directory_ + "/" + name;
    // Even a file it cannot read keeps its number: a new route must never be written over it.
    next_number_ = std::max(next_number_, numberOf(name) + 1);
    try
    {
      keep(readRoute(path), numberOf(name));
    }
    catch (const std::exception& e)
    {
      problems_.push_back(e.what());
    }
  }
  for (const std::string& name : filesEndingWith(directory_, std::string(".bag") + kPart))
    recover(directory_ + "/" + name);
}

PackedRoute RouteArchive::readRoute(const std::string& path)
{
  std::string other;
  try
  {
    rosbag::Bag bag(path, rosbag::bagmode::Read);
    rosbag::View view(bag, rosbag::TopicQuery(kTopic));
    for (const rosbag::MessageInstance& m : view)
    {
      const PackedRoute::ConstPtr route = m.instantiate<PackedRoute>();
      if (!route)
      {
        other = m.getDataType() + " " + m.getMD5Sum();
        continue;
      }
      fromMsg(*route);  // a stored route must still be valid
      return *route;
    }
  }
  catch (const std::exception& e)
  {
    throw std::runtime_error(path + ": " + e.what());
  }
  if (!other.empty())
    throw std::runtime_error(path + ": its '" + std::string(kTopic) + "' message is " + other +
                             ", not this version's lm_nav/PackedRoute " +
                             ros::message_traits::MD5Sum<PackedRoute>::value() + " (left as it is)");
  throw std::runtime_error(path + ": no '" + std::string(kTopic) + "' message of type lm_nav/PackedRoute");
}

void RouteArchive::keep(const PackedRoute& route, uint64_t number)
{
  routes_[route.id] = route;
  numbers_[route.id] = number;
  next_number_ = std::max(next_number_, number + 1);
  if (latest_.empty() || number > numbers_[latest_])
    latest_ = route.id;
}

std::string RouteArchive::fileOf(uint64_t number) const
{
  char name[40];
  std::snprintf(name, sizeof(name), "route_%04llu.bag", static_cast<unsigned long long>(number));
  return directory_ + "/" + name;
}

/// A write cut short: finished when it holds a whole route that is not stored yet, else removed.
void RouteArchive::recover(const std::string& part)
{
  const std::string path = part.substr(0, part.size() - std::strlen(kPart));
  const uint64_t number = numberOf(part.substr(directory_.size() + 1));
  std::string why;
  try
  {
    const PackedRoute route = readRoute(part);
    if (routes_.count(route.id))
      why = "already stored";
    else if (number == 0)
      why = "not a route file's name";
    else if (std::rename(part.c_str(), path.c_str()) == 0)
    {
      sync(directory_, true);
      keep(route, number);
      recovery_.push_back(part + ": an interrupted write, completed as " + route.id);
      return;
    }
    else
      why = std::string("cannot rename: ") + std::strerror(errno);
  }
  catch (const std::exception& e)
  {
    why = "incomplete";
  }
  if (std::remove(part.c_str()) == 0)
    recovery_.push_back(part + ": an interrupted write, removed (" + why + ")");
  else
    problems_.push_back(part + ": cannot remove: " + std::strerror(errno));
}

std::string RouteArchive::pathOf(const std::string& id) const
{
  const auto it = numbers_.find(id);
  return it == numbers_.end() ? "" : fileOf(it->second);
}

PackedRoute RouteArchive::add(PackedRoute route, bool* already)
{
  fromMsg(route);  // throws MessageError naming the bad field
  if (already)
    *already = false;
  if (routes_.count(route.id))
  {
    if (already)
      *already = true;
    return routes_.at(route.id);
  }
  // A route without an id is named after its file (skipping a name some route already has).
  while (route.id.empty() || routes_.count(route.id))
  {
    const std::string file = fileOf(next_number_);
    route.id = file.substr(directory_.size() + 1, file.size() - directory_.size() - 5);
    if (routes_.count(route.id))
      ++next_number_;
  }
  route.reversed = false;
  const uint64_t number = next_number_;
  const std::string path = fileOf(number);
  const std::string tmp = path + kPart;
  try
  {
    {
      rosbag::Bag bag(tmp, rosbag::bagmode::Write);
      // Bag time must be non-zero, and sim time may still be 0 when the route arrives.
      const ros::Time stamp = route.header.stamp.isZero() ? ros::Time(1, 0) : route.header.stamp;
      bag.write(kTopic, stamp, route);
      bag.close();
    }
    sync(tmp, false);
  }
  catch (const std::exception& e)
  {
    std::remove(tmp.c_str());
    throw std::runtime_error(tmp + ": cannot write the route: " + e.what());
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
  {
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": cannot store the route: " + std::strerror(errno));
  }
  sync(directory_, true);
  keep(route, number);
  return route;
}

std::optional<PackedRoute> RouteArchive::get(const std::string& id) const
{
  const auto it = routes_.find(id.empty() ? latest_ : id);
  if (it == routes_.end())
    return std::nullopt;
  return it->second;
}

}  // namespace lm_nav
