// libFuzzer target for the parameter text parser: key=value specs of trial and generator
// parameters, and the checked integer parsers under them. Built outside catkin by scripts/fuzz.sh.
// Any spec may be refused with std::invalid_argument, none may crash; an integer that parses must
// print back as the same text.
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "lm_nav/core/param_text.h"
#include "lm_nav/core/trial_params.h"
#include "lm_nav/lab/generator.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  const std::string text(reinterpret_cast<const char*>(data), size);
  if (const auto v = lm_nav::core::parseInt64(text))
  {
    if (std::to_string(*v) != text && !(text.size() > 1 && (text[0] == '0' || text.compare(0, 2, "-0") == 0)))
      std::abort();
  }
  if (const auto v = lm_nav::core::parseUint64(text))
  {
    if (std::to_string(*v) != text && text[0] != '0')
      std::abort();
  }
  try
  {
    lm_nav::core::TrialParams params;
    lm_nav::core::applyTrialSpec(params, text);
    params.validate();
  }
  catch (const std::invalid_argument&)
  {
  }
  try
  {
    lm_nav::lab::GeneratorParams params;
    lm_nav::lab::applyGeneratorSpec(params, text);
    params.validate();
  }
  catch (const std::invalid_argument&)
  {
  }
  return 0;
}
