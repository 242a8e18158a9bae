#include "route_archive.h"

#include <dirent.h>
#include <sys/stat.h>

#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "lm_nav/ros/conversions.h"

namespace lm_nav
{
namespace
{
bool endsWith(const std::string& s, const std::string& tail)
{
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

/// "route_0042" -> 42, anything else -> 0.
int numberOf(const std::string& id)
{
  if (id.size() != 10 || id.compare(0, 6, "route_") != 0)
    return 0;
  return std::atoi(id.c_str() + 6);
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
}  // namespace

RouteArchive::RouteArchive(const std::string& directory) : directory_(directory)
{
  if (directory_.empty())
    throw std::invalid_argument("parameter '~directory' is empty");
  makeDirectories(directory_);
  DIR* d = opendir(directory_.c_str());
  if (!d)
    throw std::runtime_error(directory_ + ": cannot read the directory: " + std::strerror(errno));
  std::vector<std::string> files;
  while (dirent* e = readdir(d))
  {
    const std::string name = e->d_name;
    if (endsWith(name, ".bag"))
      files.push_back(name);
  }
  closedir(d);
  std::sort(files.begin(), files.end());
  for (const std::string& name : files)
  {
    const std::string path = directory_ + "/" + name;
    try
    {
      rosbag::Bag bag(path, rosbag::bagmode::Read);
      rosbag::View view(bag, rosbag::TopicQuery(kTopic));
      bool loaded = false;
      for (const rosbag::MessageInstance& m : view)
      {
        const PackedRoute::ConstPtr route = m.instantiate<PackedRoute>();
        if (!route)
          continue;
        fromMsg(*route);  // a stored route must still be valid
        routes_[route->id] = *route;
        next_number_ = std::max(next_number_, numberOf(route->id) + 1);
        if (latest_.empty() || numberOf(route->id) > numberOf(latest_))
          latest_ = route->id;
        loaded = true;
      }
      if (!loaded)
        problems_.push_back(path + ": no '" + std::string(kTopic) + "' message of type lm_nav/PackedRoute");
    }
    catch (const std::exception& e)
    {
      problems_.push_back(path + ": " + e.what());
    }
  }
}

std::string RouteArchive::pathOf(const std::string& id) const
{
  return directory_ + "/" + id + ".bag";
}

PackedRoute RouteArchive::add(PackedRoute route)
{
  fromMsg(route);  // throws MessageError naming the bad field
  char id[16];
  std::snprintf(id, sizeof(id), "route_%04d", next_number_);
  route.id = id;
  route.reversed = false;
  const std::string path = pathOf(route.id);
  const std::string tmp = path + ".part";
  try
  {
    rosbag::Bag bag(tmp, rosbag::bagmode::Write);
    // Bag time must be non-zero, and sim time may still be 0 when the route arrives.
    const ros::Time stamp = route.header.stamp.isZero() ? ros::Time(1, 0) : route.header.stamp;
    bag.write(kTopic, stamp, route);
    bag.close();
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
  ++next_number_;
  routes_[route.id] = route;
  latest_ = route.id;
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
