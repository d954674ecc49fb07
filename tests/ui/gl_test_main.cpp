#include <QApplication>
#include <gtest/gtest.h>

#include <anchorlab/ui/scene_view.hpp>

// The GL tests need a real display (CTest label "gl"); as the application does, they set VTK's
// surface format before the QApplication exists.
int main(int argc, char** argv) {
  // Without a display QApplication would abort; offscreen instead, where the tests skip.
  if (qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY") &&
      qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
    qputenv("QT_QPA_PLATFORM", "offscreen");
  }
  ::testing::InitGoogleTest(&argc, argv);
  anchorlab::ui::SceneView::prepareSurfaceFormat();
  QApplication app(argc, argv);
  return RUN_ALL_TESTS();
}
