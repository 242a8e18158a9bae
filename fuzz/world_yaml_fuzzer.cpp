// libFuzzer target for the world YAML loader. Built outside catkin by scripts/fuzz.sh. Any input
// may be refused with WorldFileError, none may crash, hang or leak; a world that loads must save
// and load back to the same file text.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "lm_nav/lab/world_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::string saved;
  try
  {
    saved = lm_nav::lab::worldToYaml(lm_nav::lab::parseWorld(text, "fuzz.yaml"));
  }
  catch (const lm_nav::lab::WorldFileError&)
  {
    return 0;
  }
  if (lm_nav::lab::worldToYaml(lm_nav::lab::parseWorld(saved, "saved.yaml")) != saved)
    std::abort();
  return 0;
}
