#pragma once

#include <memory>

#include <QImage>
#include <QString>
#include <QWidget>

#include <anchorlab/ui/anchor_trails.hpp>
#include <anchorlab/ui/scene_builder.hpp>
#include <anchorlab/ui/snapshot_types.hpp>

class QLabel;

namespace anchorlab::ui {

/// The 3-D view: SceneBuilder's scene in a VTK render window (QVTKOpenGLNativeWidget), orbited
/// with the left mouse button, panned with the middle one (or shift + left), zoomed with the
/// wheel; R puts the camera back (resetView()).
///
/// Without OpenGL (the "offscreen" and "minimal" platforms, or no context to be had) it shows a
/// stand-in label named "scene_standin" that says why, and never creates a VTK render window;
/// the builder is updated all the same, so the scene's content can be tested headless.
/// GUI thread only.
class SceneView : public QWidget {
  Q_OBJECT

 public:
  /// Sets the default surface format VTK's OpenGL widget needs. Call before the QApplication is
  /// created (DESIGN.md §4.17); keeps VTK out of the application's includes.
  static void prepareSurfaceFormat();
  /// Whether this process can show the 3-D view: false on the "offscreen" and "minimal"
  /// platforms and when no OpenGL 3.2 context can be created. Needs a QGuiApplication.
  static bool openGlAvailable();

  explicit SceneView(QWidget* parent = nullptr);
  ~SceneView() override;

  /// Whether this view renders with OpenGL (false: it shows the stand-in).
  bool hasOpenGl() const;

  /// Shows `snapshot` with the trails of `trails`; null clears the scene. The first snapshot
  /// with a frame view places the camera (resetView()).
  void showSnapshot(const SnapshotPtr& snapshot, const AnchorTrails& trails);
  /// Draws anchor `id`'s box thicker and brighter; empty for none.
  void setHighlightedAnchor(const QString& id);
  /// Puts the camera back where the newest snapshot's sensor is (or the default viewpoint).
  void resetView();
  /// Which layers to show besides boxes and labels.
  void setOptions(const SceneBuilder::Options& options);
  /// The scene shown (also in stand-in mode).
  const SceneBuilder& builder() const { return builder_; }
  /// The rendered frame, or a grab of the stand-in without OpenGL.
  QImage grabImage();

 protected:
  void keyPressEvent(QKeyEvent* event) override;
  /// Takes R from the VTK widget before VTK's own key bindings see it.
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  /// The VTK widget, render window and interaction style; only made with OpenGL.
  struct Gl;

  void render();

  SceneBuilder builder_;
  std::unique_ptr<Gl> gl_;
  QLabel* standin_ = nullptr;
  SnapshotPtr snapshot_;
  bool camera_placed_ = false;
};

}  // namespace anchorlab::ui
