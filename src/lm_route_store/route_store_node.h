// lm_route_store: keeps every route it is sent (service `store_route`, answered once the route is
// on disk; topic `routes`, or `routes_compact` in the compact format) in bag files under ~directory
// and answers `get_route` by id or latest, optionally marked reversed for homing. Routes survive a
// restart or a crash; one id is stored once; a malformed route is refused and logged, and the
// node keeps running. ~listen names the topics it takes routes from (default both); a launch
// whose robots send none on one leaves it out, so that no subscription waits unconnected.
#ifndef LM_NAV_ROUTE_STORE_ROUTE_STORE_NODE_H
#define LM_NAV_ROUTE_STORE_ROUTE_STORE_NODE_H

#include <ros/ros.h>

#include <boost/make_shared.hpp>

#include <algorithm>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "lm_nav/GetRoute.h"
#include "lm_nav/StoreRoute.h"
#include "lm_nav/ros/compact_route.h"
#include "lm_nav/ros/conversions.h"
#include "lm_nav/ros/node_main.h"
#include "route_archive.h"

namespace lm_nav
{
class RouteStoreNode
{
public:
  RouteStoreNode(ros::NodeHandle nh, ros::NodeHandle pnh)
  {
    warnUnknownParams(pnh, {"directory", "listen"});
    const std::vector<std::string> listen = readNames(pnh, "listen", {"routes", "routes_compact"});
    for (size_t i = 0; i < listen.size(); ++i)
    {
      if (listen[i] != "routes" && listen[i] != "routes_compact")
        throw std::invalid_argument(core::paramName("~listen") + " item " + std::to_string(i) + " = '" + listen[i] +
                                    "': expected routes or routes_compact");
    }
    auto listens = [&](const char* topic) { return std::find(listen.begin(), listen.end(), topic) != listen.end(); };
    const char* home = std::getenv("HOME");
    const std::string dir = readString(pnh, "directory", std::string(home ? home : ".") + "/.ros/lm_nav_routes");
    archive_ = std::make_unique<RouteArchive>(dir);
    for (const std::string& p : archive_->problems())
      ROS_ERROR("lm_route_store: skipped %s", p.c_str());
    for (const std::string& r : archive_->recovery())
      ROS_WARN("lm_route_store: %s", r.c_str());
    latest_pub_ = pnh.advertise<PackedRoute>("latest", 1, true);
    if (auto latest = archive_->get(""))
      latest_pub_.publish(*latest);
    if (listens("routes"))
      route_sub_ = nh.subscribe("routes", 10, &RouteStoreNode::onRoute, this);
    if (listens("routes_compact"))
      compact_sub_ = nh.subscribe("routes_compact", 10, &RouteStoreNode::onCompactRoute, this);
    service_ = nh.advertiseService("get_route", &RouteStoreNode::onGet, this);
    store_service_ = nh.advertiseService("store_route", &RouteStoreNode::onStore, this);
    ROS_INFO("lm_route_store: %zu routes in %s", archive_->size(), dir.c_str());
  }

private:
  /// Stores the route unless its id is stored already; false, with the reason, when it
  /// could not be.
  bool store(const PackedRoute& msg, StoreRoute::Response& res)
  {
    try
    {
      bool already = false;
      const PackedRoute stored = archive_->add(msg, &already);
      res.duplicate = already;
      res.stored = true;
      res.id = stored.id;
      if (res.duplicate)
        return true;
      latest_pub_.publish(stored);
      ROS_INFO("lm_route_store: stored '%s' (%zu records) as %s", stored.id.c_str(), stored.entries.size(),
               archive_->pathOf(stored.id).c_str());
    }
    catch (const MessageError& e)
    {
      res.message = std::string("route rejected: ") + e.what();
      ROS_ERROR("lm_route_store: %s", res.message.c_str());
    }
    catch (const std::exception& e)
    {
      res.message = e.what();
      ROS_ERROR("lm_route_store: %s", e.what());
    }
    return res.stored;
  }

  void onRoute(const PackedRoute::ConstPtr& msg)
  {
    StoreRoute::Response res;
    store(*msg, res);
  }

  bool onStore(StoreRoute::Request& req, StoreRoute::Response& res)
  {
    if (req.route.id.empty())
      res.message = "route.id is empty: the store keeps one route per id";
    else
      store(req.route, res);
    return true;
  }

  void onCompactRoute(const CompactRoute::ConstPtr& msg)
  {
    try
    {
      onRoute(boost::make_shared<const PackedRoute>(packedMsgOf(*msg)));
    }
    catch (const MessageError& e)
    {
      ROS_ERROR("lm_route_store: compact route rejected: %s", e.what());
    }
  }

  bool onGet(GetRoute::Request& req, GetRoute::Response& res)
  {
    const auto route = archive_->get(req.id);
    res.found = route.has_value();
    if (!route)
    {
      res.message = req.id.empty() ? "the store holds no route" : "no route '" + req.id + "'";
      return true;
    }
    res.route = *route;
    res.route.reversed = req.reversed;
    return true;
  }

  std::unique_ptr<RouteArchive> archive_;
  ros::Subscriber route_sub_;
  ros::Subscriber compact_sub_;
  ros::Publisher latest_pub_;
  ros::ServiceServer service_;
  ros::ServiceServer store_service_;
};

}  // namespace lm_nav

#endif  // LM_NAV_ROUTE_STORE_ROUTE_STORE_NODE_H
