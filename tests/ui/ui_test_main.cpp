#include <QApplication>
#include <QSettings>
#include <QTemporaryDir>
#include <gtest/gtest.h>

// Widgets need a QApplication for the whole run, so the tests get their own main.
int main(int argc, char** argv) {
  // Run by hand without a display too; CTest sets the same explicitly.
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
    qputenv("QT_QPA_PLATFORM", "offscreen");
    qputenv("QT_QPA_OFFSCREEN_NO_GLX", "1");
  }
  // GoogleTest first, so its flags are gone before Qt parses the rest.
  ::testing::InitGoogleTest(&argc, argv);
  QApplication app(argc, argv);
  // The window's settings (dock layout, last source) go to a folder of this run, never the
  // user's own.
  QTemporaryDir settings_dir;
  QSettings::setDefaultFormat(QSettings::IniFormat);
  QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, settings_dir.path());
  QApplication::setOrganizationName("anchorlab-tests");
  QApplication::setApplicationName("anchorlab-ui-tests");
  return RUN_ALL_TESTS();
}
