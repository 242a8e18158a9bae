#include "lm_nav/core/observation.h"

namespace lm_nav
{
namespace core
{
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
