// libFuzzer target for the palette file reader. Built outside catkin by scripts/fuzz.sh. Any input
// may be refused with PaletteFileError, none may crash, hang or leak; a palette that loads must
// write and read back to the same file text.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "lm_nav/lab/palette_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::string saved;
  try
  {
    saved = lm_nav::vision::paletteToYaml(lm_nav::lab::parsePalette(text, "fuzz.yaml"));
  }
  catch (const lm_nav::lab::PaletteFileError&)
  {
    return 0;
  }
  if (lm_nav::vision::paletteToYaml(lm_nav::lab::parsePalette(saved, "saved.yaml")) != saved)
    std::abort();
  return 0;
}
