// Text formats of routes, as the lm_route tool reads and writes them.
//   raw triples:    step,direction,colour           (header optional)
//   packed records: first_step,first_dir,last_step,last_dir,colour
//   plans:          index,colour,behaviour
// Blank lines and lines starting with '#' are ignored; fields are trimmed.
#ifndef LM_NAV_LAB_ROUTE_IO_H
#define LM_NAV_LAB_ROUTE_IO_H

#include <functional>
#include <istream>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "lm_nav/core/route.h"

namespace lm_nav
{
namespace lab
{
/// Bad route text; what() reads "line N: what is wrong".
class RouteFormatError : public std::runtime_error
{
public:
  RouteFormatError(int line, const std::string& problem);
  int line() const
  {
    return line_;
  }

private:
  int line_;
};

constexpr const char* kRawHeader = "step,direction,colour";
constexpr const char* kRecordHeader = "first_step,first_dir,last_step,last_dir,colour";
constexpr const char* kPlanHeader = "index,colour,behaviour";

/// Streams raw triples to `sink` (constant memory); steps must not decrease.
void readRawTriples(std::istream& in, const std::function<void(const core::RawTriple&)>& sink);
std::vector<core::RawTriple> readRawTriples(std::istream& in);
/// Packed records in route order (sorted by last_step, as written by writeRecords()).
std::vector<core::RouteRecord> readRecords(std::istream& in);

/// The header line, then one line per record.
void writeRecords(std::ostream& out, const std::vector<core::RouteRecord>& records);
/// One record's line, without the header.
void writeRecord(std::ostream& out, const core::RouteRecord& record);
/// The same line appended to a string.
void appendRecord(std::string& out, const core::RouteRecord& record);
void writePlan(std::ostream& out, const std::vector<core::PlanStep>& plan);

}  // namespace lab
}  // namespace lm_nav

#endif  // LM_NAV_LAB_ROUTE_IO_H
