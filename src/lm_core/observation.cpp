#include "lm_nav/core/observation.h"

#include <cstring>

namespace lm_nav
{
namespace core
{
namespace
{
/// a == b. Colours of one world mostly share a length and differ in their last characters
/// ("lm_07", "lm_12"): those are compared first, before the whole string.
bool sameColour(const std::string& a, const std::string& b)
{
  const size_t n = a.size();
  return n == b.size() && (n == 0 || (a[n - 1] == b[n - 1] && std::memcmp(a.data(), b.data(), n) == 0));
}

const SeenObject* findIn(const std::vector<SeenObject>& list, const std::string& colour)
{
  for (const SeenObject& o : list)
  {
    if (sameColour(o.colour, colour))
      return &o;
  }
  return nullptr;
}
}  // namespace

const SeenObject* Observation::findLandmark(const std::string& colour) const
{
  return findIn(landmarks, colour);
}

const SeenObject* Observation::findObject(const std::string& colour) const
{
  return findIn(objects, colour);
}

const char* toString(Action a)
{
  switch (a)
  {
    case Action::Stop:
      return "stop";
    case Action::GoFwd:
      return "gofwd";
    case Action::GoBack:
      return "goback";
    case Action::GoLeft:
      return "goleft";
    case Action::GoRight:
      return "goright";
  }
  return "?";
}

}  // namespace core
}  // namespace lm_nav
