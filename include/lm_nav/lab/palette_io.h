// Palette files (YAML): the colours a camera tells apart, for a world or for a real camera.
#ifndef LM_NAV_LAB_PALETTE_IO_H
#define LM_NAV_LAB_PALETTE_IO_H

#include <cstdint>
#include <stdexcept>
#include <string>

#include "lm_nav/vision/camera.h"

namespace lm_nav
{
namespace lab
{
/// The largest palette file read, in bytes: a full palette (Palette::capacity() entries with the
/// longest names) is under 64 KiB.
constexpr int64_t kMaxPaletteFileBytes = 1 << 20;

/// A palette file that cannot be used. what() reads "<file>: field '<field>': <problem>" (or
/// "<file>: <problem>" when no single field is at fault).
class PaletteFileError : public std::runtime_error
{
public:
  PaletteFileError(const std::string& file, const std::string& field, const std::string& problem);
};

/// Parses palette YAML:
///   landmarks: [{name: red, rgb: [255, 0, 0]}, ...]
///   objects:   [{name: food, rgb: [0, 0, 255]}, {name: nest, rgb: [...]}]
/// Both keys are required (either list may be empty), no other key is allowed. Names follow the
/// route format's colour grammar; colours are vision::Palette::fromColours's rules. `source` names
/// the text in errors. Throws PaletteFileError.
vision::Palette parsePalette(const std::string& yaml_text, const std::string& source);
/// Reads a palette file, refused before reading when larger than kMaxPaletteFileBytes.
vision::Palette loadPalette(const std::string& path);

}  // namespace lab
}  // namespace lm_nav

#endif  // LM_NAV_LAB_PALETTE_IO_H
