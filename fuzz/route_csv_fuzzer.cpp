// libFuzzer target for the route CSV reader (raw triples and packed records). Built outside catkin
// by scripts/fuzz.sh. Any input may be refused with RouteFormatError, none may crash, hang or leak;
// records that read must write and read back unchanged.
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>

#include "lm_nav/core/route.h"
#include "lm_nav/lab/route_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  const std::string text(reinterpret_cast<const char*>(data), size);
  try
  {
    std::istringstream in(text);
    lm_nav::core::RoutePacker packer;
    lm_nav::lab::readRawTriples(in, [&](const lm_nav::core::RawTriple& t) { packer.add(t); });
    (void)packer.packed().plan(lm_nav::core::FrontSides::Bypass);
  }
  catch (const lm_nav::lab::RouteFormatError&)
  {
  }
  std::vector<lm_nav::core::RouteRecord> records;
  try
  {
    std::istringstream in(text);
    records = lm_nav::lab::readRecords(in);
  }
  catch (const lm_nav::lab::RouteFormatError&)
  {
    return 0;
  }
  std::ostringstream out;
  lm_nav::lab::writeRecords(out, records);
  std::istringstream again(out.str());
  if (!(lm_nav::lab::readRecords(again) == records))
    std::abort();
  const lm_nav::core::PackedRoute route(records);
  (void)route.plan(lm_nav::core::FrontSides::MoveTo);
  (void)route.reversedPlan(lm_nav::core::FrontSides::Bypass);
  return 0;
}
