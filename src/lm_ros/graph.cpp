#include "lm_nav/ros/graph.h"

#include <ros/master.h>
#include <ros/network.h>
#include <ros/this_node.h>
#include <ros/xmlrpc_manager.h>
#include <xmlrpcpp/XmlRpc.h>

#include <map>
#include <set>
#include <utility>
#include <vector>

namespace lm_nav
{
namespace
{
using XmlRpc::XmlRpcValue;

bool isArray(const XmlRpcValue& v, int size)
{
  return v.getType() == XmlRpcValue::TypeArray && v.size() >= size;
}

/// A master call's payload, or false (the master is away or refused).
bool askMaster(const std::string& method, XmlRpcValue request, XmlRpcValue& payload)
{
  XmlRpcValue response;
  return ros::master::execute(method, request, response, payload, false);
}

/// The XML-RPC URI of a node, or "" when the master does not know it.
std::string uriOf(const std::string& node)
{
  XmlRpcValue request, payload;
  request[0] = ros::this_node::getName();
  request[1] = node;
  if (!askMaster("lookupNode", request, payload) || payload.getType() != XmlRpcValue::TypeString)
    return "";
  return static_cast<std::string>(payload);
}

/// (topic, the other end) of each connection a node lists in one direction: "i" gives the
/// publishers' URIs of its subscriptions, "o" the subscribers' names of its publications.
using Links = std::set<std::pair<std::string, std::string>>;

bool busInfo(const std::string& uri, const std::string& direction, Links& links)
{
  std::string host;
  uint32_t port = 0;
  if (!ros::network::splitURI(uri, host, port))
    return false;
  XmlRpc::XmlRpcClient client(host.c_str(), static_cast<int>(port), "/");
  XmlRpcValue params, result;
  params[0] = ros::this_node::getName();
  if (!client.execute("getBusInfo", params, result) || !isArray(result, 3) ||
      result[0].getType() != XmlRpcValue::TypeInt || static_cast<int>(result[0]) != 1 ||
      result[2].getType() != XmlRpcValue::TypeArray)
    return false;
  for (int k = 0; k < result[2].size(); ++k)
  {
    XmlRpcValue& c = result[2][k];
    if (!isArray(c, 5) || c[1].getType() != XmlRpcValue::TypeString || c[2].getType() != XmlRpcValue::TypeString ||
        c[4].getType() != XmlRpcValue::TypeString || static_cast<std::string>(c[2]) != direction)
      continue;
    links.emplace(static_cast<std::string>(c[4]), static_cast<std::string>(c[1]));
  }
  return true;
}

/// Each topic `node` subscribes to, with its publishers, as the master has them.
bool topicsOf(const std::string& node, std::map<std::string, std::vector<std::string>>& publishers)
{
  XmlRpcValue request, state;
  request[0] = ros::this_node::getName();
  if (!askMaster("getSystemState", request, state) || !isArray(state, 2))
    return false;
  std::map<std::string, std::vector<std::string>> all;
  for (int k = 0; k < state[0].size(); ++k)
  {
    XmlRpcValue& entry = state[0][k];
    if (!isArray(entry, 2) || entry[1].getType() != XmlRpcValue::TypeArray)
      continue;
    for (int p = 0; p < entry[1].size(); ++p)
      all[static_cast<std::string>(entry[0])].push_back(static_cast<std::string>(entry[1][p]));
  }
  for (int k = 0; k < state[1].size(); ++k)
  {
    XmlRpcValue& entry = state[1][k];
    if (!isArray(entry, 2) || entry[1].getType() != XmlRpcValue::TypeArray)
      continue;
    for (int s = 0; s < entry[1].size(); ++s)
    {
      if (static_cast<std::string>(entry[1][s]) == node)
        publishers[static_cast<std::string>(entry[0])] = all[static_cast<std::string>(entry[0])];
    }
  }
  return true;
}
}  // namespace

std::string subscriptionGap(const std::string& name)
{
  const std::string node = name.empty() || name[0] == '/' ? name : "/" + name;
  const std::string uri = uriOf(node);
  if (uri.empty())
    return "node " + node + " is not up";
  std::map<std::string, std::vector<std::string>> topics;
  if (!topicsOf(node, topics))
    return "the master does not answer";
  if (topics.empty())
    return node + " subscribes to nothing yet";
  Links in, out;
  if (!busInfo(uri, "i", in))
    return node + " does not list its connections";
  const std::string self = ros::this_node::getName();
  if (!busInfo(ros::XMLRPCManager::instance()->getServerURI(), "o", out))
    return self + " does not list its own connections";
  std::map<std::string, std::string> uris;
  for (const auto& [topic, publishers] : topics)
  {
    for (const std::string& publisher : publishers)
    {
      if (publisher != self && uris.count(publisher) == 0)
        uris[publisher] = uriOf(publisher);
      const bool connected = publisher == self ? out.count({topic, node}) > 0 : in.count({topic, uris[publisher]}) > 0;
      if (!connected)
        return node + " is not connected to " + publisher + " on " + topic + " yet";
    }
  }
  return "";
}
}  // namespace lm_nav
