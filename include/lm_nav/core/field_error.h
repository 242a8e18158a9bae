// An error about one field of an input (a world file's `landmarks[3].colour`, a palette's entry):
// its message, and the field and what is wrong with it apart, for callers that say them their own
// way (a file's name in front, a parameter's).
#ifndef LM_NAV_CORE_FIELD_ERROR_H
#define LM_NAV_CORE_FIELD_ERROR_H

#include <string>
#include <utility>

namespace lm_nav
{
namespace core
{
/// `Base` is the standard exception the error is (std::runtime_error for bad input read from a
/// file, std::invalid_argument for a bad value given to a constructor); `what` its message.
template <typename Base>
class FieldError : public Base
{
public:
  FieldError(const std::string& what, std::string field, std::string problem)
    : Base(what), field_(std::move(field)), problem_(std::move(problem))
  {
  }
  const std::string& field() const
  {
    return field_;
  }
  const std::string& problem() const
  {
    return problem_;
  }

private:
  std::string field_;
  std::string problem_;
};

}  // namespace core
}  // namespace lm_nav

#endif  // LM_NAV_CORE_FIELD_ERROR_H
