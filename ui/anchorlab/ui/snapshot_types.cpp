#include <anchorlab/ui/snapshot_types.hpp>

namespace anchorlab::ui {

void registerSnapshotMetaType() {
  // A function-local static is initialised exactly once even when threads race here.
  static const int kId = [] {
    // Registered under both spellings: signals declare the full type (so moc and QSignalSpy
    // resolve it), while code may use the alias.
    qRegisterMetaType<SnapshotPtr>("anchorlab::ui::SnapshotPtr");
    qRegisterMetaType<CandidateList>("anchorlab::ui::CandidateList");
    qRegisterMetaType<AnnotationCounts>("anchorlab::ui::AnnotationCounts");
    return qRegisterMetaType<SnapshotPtr>();
  }();
  static_cast<void>(kId);
}

}  // namespace anchorlab::ui
