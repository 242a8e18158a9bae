// The message of the exception a call throws, or "" when it throws none: tests compare it exactly.
#ifndef LM_NAV_TEST_ERROR_OF_H
#define LM_NAV_TEST_ERROR_OF_H

#include <exception>
#include <string>

namespace lm_nav
{
namespace test
{
template <typename Error = std::exception, typename Call>
std::string errorOf(Call&& call)
{
  try
  {
    call();
  }
  catch (const Error& e)
  {
    return e.what();
  }
  return "";
}

}  // namespace test
}  // namespace lm_nav

#endif  // LM_NAV_TEST_ERROR_OF_H
