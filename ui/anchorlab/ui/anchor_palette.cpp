#include <array>
#include <cstdint>

#include <anchorlab/ui/anchor_palette.hpp>

namespace anchorlab::ui {

QColor anchorColor(const std::string& anchor_id) {
  // Hues of a qualitative palette (ColorBrewer "Paired"-like), dark enough for white labels.
  static const std::array<QColor, 12> kPalette = {
      QColor(31, 119, 180),  QColor(255, 127, 14), QColor(44, 160, 44),   QColor(214, 39, 40),
      QColor(148, 103, 189), QColor(140, 86, 75),  QColor(227, 119, 194), QColor(127, 127, 127),
      QColor(188, 189, 34),  QColor(23, 190, 207), QColor(57, 59, 121),   QColor(173, 73, 74)};
  // FNV-1a: stable across runs and platforms, unlike std::hash.
  std::uint32_t hash = 2166136261u;
  for (const char c : anchor_id) {
    hash = (hash ^ static_cast<std::uint8_t>(c)) * 16777619u;
  }
  return kPalette[hash % kPalette.size()];
}

}  // namespace anchorlab::ui
