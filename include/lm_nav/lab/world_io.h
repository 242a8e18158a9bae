// World files (YAML): load and save.
#ifndef LM_NAV_LAB_WORLD_IO_H
#define LM_NAV_LAB_WORLD_IO_H

#include <stdexcept>
#include <string>

#include "lm_nav/core/field_error.h"
#include "lm_nav/core/world.h"

namespace lm_nav
{
namespace lab
{
/// A world file that cannot be used. what() reads "<file>: field '<field>': <problem>" (or
/// "<file>: <problem>" when no single field is at fault).
class WorldFileError : public core::FieldError<std::runtime_error>
{
public:
  WorldFileError(const std::string& file, const std::string& field, const std::string& problem);
  const std::string& file() const
  {
    return file_;
  }

private:
  std::string file_;
};

/// Reads a world file. Throws WorldFileError.
core::World loadWorld(const std::string& path);
/// loadWorld() for a trial, which needs a target: a world without one (a colony's, with food
/// sources only) is refused as WorldFileError naming the file and the field 'target'.
core::World loadTrialWorld(const std::string& path);
/// Parses world YAML text; `source` names it in errors.
core::World parseWorld(const std::string& yaml_text, const std::string& source);
/// YAML text of a world; parseWorld(worldToYaml(w)) gives w back.
std::string worldToYaml(const core::World& world);
/// Writes a world file atomically (temporary file, then rename). Throws std::runtime_error.
void saveWorld(const core::World& world, const std::string& path);

}  // namespace lab
}  // namespace lm_nav

#endif  // LM_NAV_LAB_WORLD_IO_H
