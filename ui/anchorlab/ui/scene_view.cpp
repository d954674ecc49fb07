#include <QGuiApplication>
#include <QKeyEvent>
#include <QLabel>
#include <QOpenGLContext>
#include <QSurfaceFormat>
#include <QVBoxLayout>
#include <QVTKOpenGLNativeWidget.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

#include <anchorlab/ui/scene_view.hpp>

namespace anchorlab::ui {

namespace {

/// VTK's trackball camera without its one-letter key bindings: 'w' would turn every actor to
/// wireframe, 'r' would fit the camera to the bounds instead of the sensor's view, 'e'/'q'
/// would try to end the application. Mouse orbit, pan and zoom stay.
class MouseOnlyTrackballStyle : public vtkInteractorStyleTrackballCamera {
 public:
  static MouseOnlyTrackballStyle* New();
  void OnChar() override {}

  // The macro ends in "public:", so a ';' after it is an empty declaration -Wpedantic flags.
  // clang-format off
  vtkTypeMacro(MouseOnlyTrackballStyle, vtkInteractorStyleTrackballCamera)
  // clang-format on
};

vtkStandardNewMacro(MouseOnlyTrackballStyle);

/// Why there is no OpenGL here, for the stand-in; empty when there is. Needs a QGuiApplication.
QString missingOpenGlReason() {
  const QString platform = QGuiApplication::platformName();
  if (platform == QLatin1String("offscreen") || platform == QLatin1String("minimal")) {
    return QStringLiteral("the '%1' platform has none").arg(platform);
  }
  QOpenGLContext context;
  context.setFormat(QSurfaceFormat::defaultFormat());
  if (!context.create()) {
    return QStringLiteral("no OpenGL context could be created on the '%1' platform").arg(platform);
  }
  // VTK's OpenGL2 back end needs 3.2 at least.
  const QSurfaceFormat format = context.format();
  if (qMakePair(format.majorVersion(), format.minorVersion()) < qMakePair(3, 2)) {
    return QStringLiteral("the '%1' platform offers OpenGL %2.%3, VTK needs 3.2")
        .arg(platform)
        .arg(format.majorVersion())
        .arg(format.minorVersion());
  }
  return {};
}

/// Probed once per process: the platform does not change, and a context costs time.
const QString& cachedMissingOpenGlReason() {
  static const QString reason = missingOpenGlReason();
  return reason;
}

}  // namespace

struct SceneView::Gl {
  /// A child of the view; deleted first in ~SceneView, while the renderer it shows lives.
  QVTKOpenGLNativeWidget* widget = nullptr;
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  vtkNew<MouseOnlyTrackballStyle> style;
};

void SceneView::prepareSurfaceFormat() {
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
}

bool SceneView::openGlAvailable() {
  // Without an application the answer would be cached wrong for the whole process.
  if (!QGuiApplication::instance()) {
    return false;
  }
  return cachedMissingOpenGlReason().isEmpty();
}

SceneView::SceneView(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("scene_view"));
  setFocusPolicy(Qt::StrongFocus);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  if (!openGlAvailable()) {
    standin_ = new QLabel(this);
    standin_->setObjectName(QStringLiteral("scene_standin"));
    standin_->setAlignment(Qt::AlignCenter);
    standin_->setWordWrap(true);
    standin_->setMargin(12);
    standin_->setText(tr("3-D view needs OpenGL: %1. The map and camera views show the same "
                         "anchors and particles.")
                          .arg(cachedMissingOpenGlReason()));
    layout->addWidget(standin_);
    return;
  }
  gl_ = std::make_unique<Gl>();
  gl_->widget = new QVTKOpenGLNativeWidget(this);
  gl_->widget->setObjectName(QStringLiteral("scene_vtk_widget"));
  gl_->widget->setRenderWindow(gl_->window);
  gl_->window->AddRenderer(builder_.renderer());
  gl_->window->GetInteractor()->SetInteractorStyle(gl_->style);
  gl_->widget->installEventFilter(this);
  layout->addWidget(gl_->widget);
}

SceneView::~SceneView() {
  if (gl_) {
    // Release the GL resources while the renderer and its actors still exist.
    delete gl_->widget;
  }
}

bool SceneView::hasOpenGl() const {
  return gl_ != nullptr;
}

void SceneView::showSnapshot(const SnapshotPtr& snapshot, const AnchorTrails& trails) {
  snapshot_ = snapshot;
  if (snapshot) {
    builder_.update(*snapshot, trails);
  } else {
    builder_.update(pipeline::Snapshot{}, AnchorTrails{});
  }
  if (!camera_placed_ && snapshot && snapshot->view) {
    camera_placed_ = true;
    builder_.resetCamera(snapshot.get());
  }
  render();
}

void SceneView::setHighlightedAnchor(const QString& id) {
  builder_.setHighlightedAnchor(id.toStdString());
  render();
}

void SceneView::resetView() {
  builder_.resetCamera(snapshot_.get());
  render();
}

void SceneView::setOptions(const SceneBuilder::Options& options) {
  builder_.setOptions(options);
  render();
}

QImage SceneView::grabImage() {
  if (!gl_) {
    return grab().toImage();
  }
  render();
  return gl_->widget->grabFramebuffer();
}

void SceneView::keyPressEvent(QKeyEvent* event) {
  if (event->key() == Qt::Key_R && event->modifiers() == Qt::NoModifier) {
    resetView();
    event->accept();
    return;
  }
  QWidget::keyPressEvent(event);
}

bool SceneView::eventFilter(QObject* watched, QEvent* event) {
  if (gl_ && watched == gl_->widget && event->type() == QEvent::KeyPress) {
    const auto* key = static_cast<QKeyEvent*>(event);
    if (key->key() == Qt::Key_R && key->modifiers() == Qt::NoModifier) {
      resetView();
      return true;
    }
  }
  return QWidget::eventFilter(watched, event);
}

void SceneView::render() {
  if (gl_) {
    // Renders into the widget's framebuffer; the widget shows it at its next paint.
    gl_->window->Render();
  }
}

}  // namespace anchorlab::ui
