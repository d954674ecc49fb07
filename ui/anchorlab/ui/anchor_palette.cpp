#include <array>
#include <map>
#include <mutex>

#include <anchorlab/ui/anchor_palette.hpp>

namespace anchorlab::ui {

QColor anchorColor(const std::string& anchor_id) {
  // A qualitative palette (after Tableau's), dark enough for white labels; no grey, which the
  // views keep for lost anchors.
  static const std::array<QColor, 12> kPalette = {
      QColor(31, 119, 180),  QColor(255, 127, 14), QColor(44, 160, 44),   QColor(214, 39, 40),
      QColor(148, 103, 189), QColor(140, 86, 75),  QColor(227, 119, 194), QColor(0, 128, 128),
      QColor(188, 189, 34),  QColor(23, 190, 207), QColor(57, 59, 121),   QColor(173, 73, 74)};
  static std::mutex mutex;
  static std::map<std::string, std::size_t> order;
  const std::lock_guard<std::mutex> lock(mutex);
  const std::size_t index = order.emplace(anchor_id, order.size()).first->second;
  return kPalette[index % kPalette.size()];
}

}  // namespace anchorlab::ui
