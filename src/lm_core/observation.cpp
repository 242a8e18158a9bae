#include "lm_nav/core/observation.h"

namespace lm_nav
{
namespace core
{
namespace
{
const SeenObject* findIn(const std::vector<SeenObject>& list, const std::string& colour)
{
  for (const SeenObject& o : list)
  {
    if (o.colour == colour)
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
