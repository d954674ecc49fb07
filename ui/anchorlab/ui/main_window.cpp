#include <QAction>
#include <QComboBox>
#include <QDockWidget>
#include <QHeaderView>
#include <QKeySequence>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QScrollBar>
#include <QSignalBlocker>
#include <QSortFilterProxyModel>
#include <QStatusBar>
#include <QStyle>
#include <QTableView>
#include <QToolBar>
#include <QVBoxLayout>

// The window's construction: views, docks, actions, menus and bars. What happens as snapshots
// arrive and the user navigates is in main_window_playback.cpp (one class, two files, so each
// stays readable).

#include <anchorlab/common/version.hpp>
#include <anchorlab/ui/anchor_table_model.hpp>
#include <anchorlab/ui/camera_view.hpp>
#include <anchorlab/ui/elided_label.hpp>
#include <anchorlab/ui/event_log_model.hpp>
#include <anchorlab/ui/main_window.hpp>
#include <anchorlab/ui/map_view.hpp>
#include <anchorlab/ui/query_panel.hpp>
#include <anchorlab/ui/replay_controller.hpp>
#include <anchorlab/ui/scene_view.hpp>
#include <anchorlab/ui/shortcuts_dialog.hpp>
#include <anchorlab/ui/timeline_widget.hpp>

namespace anchorlab::ui {
namespace {

QTableView* makeTableView() {
  auto* view = new QTableView;
  view->setSelectionBehavior(QAbstractItemView::SelectRows);
  view->setSelectionMode(QAbstractItemView::SingleSelection);
  view->setEditTriggers(QAbstractItemView::NoEditTriggers);
  view->setAlternatingRowColors(true);
  view->setWordWrap(false);
  view->verticalHeader()->setVisible(false);
  // Fixed row heights: the log holds up to 10000 rows and must not measure each one.
  view->verticalHeader()->setSectionResizeMode(QHeaderView::Fixed);
  view->verticalHeader()->setDefaultSectionSize(view->fontMetrics().height() + 6);
  view->horizontalHeader()->setStretchLastSection(true);
  return view;
}

QAction* makeAction(QObject* parent, const char* name, const QString& text,
                    const QList<QKeySequence>& keys, const QString& tip) {
  auto* action = new QAction(text, parent);
  action->setObjectName(QString::fromLatin1(name));
  action->setShortcuts(keys);
  action->setToolTip(tip);
  return action;
}

}  // namespace

MainWindow::MainWindow(ReplayController* controller, QWidget* parent)
    : QMainWindow(parent),
      controller_(controller),
      anchor_model_(new AnchorTableModel(this)),
      event_model_(new EventLogModel(EventLogModel::kDefaultMaxRows, this)) {
  Q_ASSERT(controller_ != nullptr);
  registerSnapshotMetaType();
  setWindowTitle(QStringLiteral("anchorlab"));
  resize(1440, 920);
  wall_clock_.start();

  render_timer_.setSingleShot(true);
  render_timer_.setInterval(kRenderIntervalMs);
  connect(&render_timer_, &QTimer::timeout, this, &MainWindow::render);

  createViews();
  createActions();
  createViewMenu();
  createAnnotation();
  createStatusBar();
  connectController();
}

MainWindow::~MainWindow() = default;

void MainWindow::createActions() {
  auto* file_menu = menuBar()->addMenu(tr("&File"));
  open_menu_ = file_menu->addMenu(tr("&Open"));
  open_menu_->setObjectName(QStringLiteral("open_menu"));
  open_menu_->setEnabled(false);  // until setSourceFactory
  QAction* export_action = makeAction(this, "export_action", tr("&Export anchors…"),
                                      {QKeySequence(Qt::CTRL | Qt::Key_E)},
                                      tr("Save the anchors of the shown frame as JSON"));
  connect(export_action, &QAction::triggered, this, &MainWindow::chooseExportFile);
  file_menu->addAction(export_action);
  file_menu->addSeparator();
  QAction* quit = file_menu->addAction(tr("&Quit"), this, &QWidget::close);
  quit->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Q));

  const auto icon = [this](QStyle::StandardPixmap pixmap) { return style()->standardIcon(pixmap); };
  play_action_ = makeAction(this, "play_action", tr("Play"), {QKeySequence(Qt::Key_Space)},
                            tr("Play / pause (Space)"));
  play_action_->setIcon(icon(QStyle::SP_MediaPlay));
  play_action_->setCheckable(true);
  connect(play_action_, &QAction::triggered, this, &MainWindow::togglePlay);
  step_action_ = makeAction(this, "step_action", tr("Step"),
                            {QKeySequence(Qt::Key_Right), QKeySequence(Qt::Key_Period)},
                            tr("One frame forward while paused (Right, .)"));
  step_action_->setIcon(icon(QStyle::SP_MediaSeekForward));
  connect(step_action_, &QAction::triggered, this, &MainWindow::onStep);
  step_back_action_ = makeAction(this, "step_back_action", tr("Step back"),
                                 {QKeySequence(Qt::Key_Left), QKeySequence(Qt::Key_Comma)},
                                 tr("One frame back in the history (Left, ,)"));
  step_back_action_->setIcon(icon(QStyle::SP_MediaSeekBackward));
  connect(step_back_action_, &QAction::triggered, this, &MainWindow::stepBack);
  live_action_ = makeAction(this, "live_action", tr("Live"), {QKeySequence(Qt::Key_End)},
                            tr("Show the newest frame again (End)"));
  connect(live_action_, &QAction::triggered, this, &MainWindow::showLive);
  restart_action_ =
      makeAction(this, "restart_action", tr("Restart"), {QKeySequence(Qt::CTRL | Qt::Key_R)},
                 tr("Start over at frame 0 with new anchors (Ctrl+R)"));
  restart_action_->setIcon(icon(QStyle::SP_MediaSkipBackward));
  connect(restart_action_, &QAction::triggered, this, &MainWindow::onRestart);
  freeze_action_ = makeAction(this, "freeze_action", tr("Freeze"), {QKeySequence(Qt::Key_F)},
                              tr("Pause the source and hold the scene for annotation (F; Esc "
                                 "unfreezes)"));
  freeze_action_->setCheckable(true);
  connect(freeze_action_, &QAction::triggered, this, &MainWindow::toggleFreeze);
  auto* unfreeze = new QAction(this);
  unfreeze->setShortcut(QKeySequence(Qt::Key_Escape));
  connect(unfreeze, &QAction::triggered, this, [this] {
    if (freeze_action_->isChecked()) {
      freeze_action_->setChecked(false);
      toggleFreeze();
    }
  });
  addAction(unfreeze);

  speed_box_ = new QComboBox;
  speed_box_->setObjectName(QStringLiteral("speed_box"));
  speed_box_->setToolTip(tr("Replay speed relative to stream time"));
  for (const double factor : {0.5, 1.0, 2.0, 4.0}) {
    speed_box_->addItem(tr("%1×").arg(factor), factor);
  }
  speed_box_->addItem(tr("max"), 0.0);
  const double speed = controller_->speed() > 0.0 ? controller_->speed() : 0.0;
  int current = speed_box_->findData(speed);
  if (current < 0) {
    // A speed given on the command line that the list lacks still shows truthfully.
    speed_box_->addItem(tr("%1×").arg(speed), speed);
    current = speed_box_->count() - 1;
  }
  speed_box_->setCurrentIndex(current);
  connect(speed_box_, qOverload<int>(&QComboBox::currentIndexChanged), this,
          [this](int index) { controller_->setSpeed(speed_box_->itemData(index).toDouble()); });

  const QList<QAction*> replay = {play_action_, step_back_action_, step_action_,
                                  live_action_, restart_action_,   freeze_action_};
  menuBar()->addMenu(tr("&Replay"))->addActions(replay);
  auto* toolbar = addToolBar(tr("Replay"));
  toolbar->setObjectName(QStringLiteral("replay_toolbar"));
  toolbar->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  toolbar->addActions(replay);
  toolbar->addSeparator();
  toolbar->addWidget(new QLabel(tr(" Speed ")));
  toolbar->addWidget(speed_box_);
  if (controller_->isRemote()) {
    // Monitor mode: the remote node's run, pace and input are its own.
    setWindowTitle(
        tr("anchorlab — monitoring %1").arg(QString::fromStdString(controller_->sourceName())));
    restart_action_->setEnabled(false);
    speed_box_->setEnabled(false);
    connect(controller_, &ReplayController::sourceStatus, this, [this](const QString& status) {
      statusBar()->showMessage(
          tr("%1: %2").arg(QString::fromStdString(controller_->sourceName()), status), 5000);
    });
  }
}

void MainWindow::createViewMenu() {
  auto* view_menu = menuBar()->addMenu(tr("&View"));
  reset_view_action_ = makeAction(this, "reset_view_action", tr("Reset views"),
                                  {QKeySequence(Qt::Key_Home), QKeySequence(Qt::Key_R)},
                                  tr("Fit the map and the 3-D view to the table (Home, R)"));
  connect(reset_view_action_, &QAction::triggered, this, &MainWindow::resetViews);
  const auto toggle = [&](const char* name, const QString& text, const QKeySequence& key,
                          const QString& tip) {
    QAction* action = makeAction(this, name, text, {key}, tip);
    action->setCheckable(true);
    action->setChecked(true);
    connect(action, &QAction::toggled, this, [this] { showInViews(shown_); });
    return action;
  };
  depth_action_ = toggle("depth_action", tr("Depth image"), QKeySequence(Qt::Key_D),
                         tr("The camera view shows depth instead of colour (D)"));
  depth_action_->setChecked(false);
  particles_action_ = toggle("particles_action", tr("Particles"), QKeySequence(Qt::Key_P),
                             tr("Draw the reasoner's particles (P)"));
  trails_action_ = toggle("trails_action", tr("Trails"), QKeySequence(Qt::Key_T),
                          tr("Draw where anchors were in the last frames (T)"));
  cloud_action_ = toggle("cloud_action", tr("Point cloud"), QKeySequence(Qt::Key_C),
                         tr("The 3-D view shows the frame's point cloud (C)"));
  view_menu->addActions(
      {reset_view_action_, depth_action_, particles_action_, trails_action_, cloud_action_});
  view_menu->addSeparator();
  QMenu* screenshot_menu = view_menu->addMenu(tr("Save &screenshot"));
  screenshot_menu->addAction(tr("Whole window…"), this,
                             [this] { saveViewImage(this, tr("window")); });
  screenshot_menu->addAction(tr("Camera view…"), this,
                             [this] { saveViewImage(camera_view_, tr("camera view")); });
  screenshot_menu->addAction(tr("Map…"), this, [this] { saveViewImage(map_view_, tr("map")); });
  screenshot_menu->addAction(tr("3-D view…"), this,
                             [this] { saveViewImage(scene_view_, tr("3-D view")); });
  view_menu->addSeparator();
  QMenu* docks = view_menu->addMenu(tr("&Panels"));
  for (QDockWidget* dock : findChildren<QDockWidget*>()) {
    docks->addAction(dock->toggleViewAction());
  }

  auto* help_menu = menuBar()->addMenu(tr("&Help"));
  QAction* shortcuts =
      makeAction(this, "shortcuts_action", tr("&Shortcuts"), {QKeySequence(Qt::Key_F1)},
                 tr("List the keyboard shortcuts (F1)"));
  connect(shortcuts, &QAction::triggered, this, &MainWindow::showShortcuts);
  help_menu->addAction(shortcuts);
  help_menu->addAction(tr("&About anchorlab"), this, &MainWindow::showAbout);
}

QDockWidget* MainWindow::addDock(const QString& title, const QString& name, QWidget* content,
                                 Qt::DockWidgetArea area) {
  auto* dock = new QDockWidget(title, this);
  dock->setObjectName(name);
  dock->setWidget(content);
  addDockWidget(area, dock);
  return dock;
}

void MainWindow::createViews() {
  camera_view_ = new CameraView;
  camera_view_->setObjectName(QStringLiteral("camera_view"));
  setCentralWidget(camera_view_);
  map_view_ = new MapView;
  map_view_->setObjectName(QStringLiteral("map_view"));
  scene_view_ = new SceneView;
  scene_view_->setObjectName(QStringLiteral("scene_view"));
  QDockWidget* map_dock =
      addDock(tr("Map (top-down)"), QStringLiteral("map_dock"), map_view_, Qt::RightDockWidgetArea);
  QDockWidget* scene_dock =
      addDock(tr("3-D view"), QStringLiteral("scene_dock"), scene_view_, Qt::RightDockWidgetArea);

  anchor_proxy_ = new QSortFilterProxyModel(this);
  anchor_proxy_->setSourceModel(anchor_model_);
  anchor_proxy_->setSortRole(Qt::UserRole);
  anchor_view_ = makeTableView();
  anchor_view_->setObjectName(QStringLiteral("anchor_table"));
  anchor_view_->setModel(anchor_proxy_);
  anchor_view_->setSortingEnabled(true);
  // Creation order until the user clicks a header.
  anchor_view_->horizontalHeader()->setSortIndicator(-1, Qt::AscendingOrder);
  anchor_view_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  connect(anchor_view_->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
          [this](const QModelIndex& current) {
            if (current.isValid()) {
              const int row = anchor_proxy_->mapToSource(current).row();
              selectAnchor(QString::fromStdString(anchor_model_->anchorAt(row).id));
            }
          });

  event_view_ = makeTableView();
  event_view_->setObjectName(QStringLiteral("event_log"));
  event_view_->setModel(event_model_);
  event_view_->setToolTip(tr("Double-click an event to show its frame"));
  const QFontMetrics metrics = event_view_->fontMetrics();
  const auto fit = [&](int column, const QString& sample) {
    event_view_->setColumnWidth(column, metrics.horizontalAdvance(sample) + 24);
  };
  fit(EventLogModel::kFrame, QStringLiteral("000000"));
  fit(EventLogModel::kTime, QStringLiteral("0000.000"));
  fit(EventLogModel::kAction, QStringLiteral("re-acquire"));
  fit(EventLogModel::kAnchor, QStringLiteral("container-00"));
  fit(EventLogModel::kPercept, QStringLiteral("percept"));
  fit(EventLogModel::kScore, QStringLiteral("-0.000"));
  connect(event_view_, &QTableView::activated, this, [this](const QModelIndex& index) {
    showFrame(event_model_->eventAt(index.row()).frame);
  });
  // Follow the newest row only while the user is at the bottom, so reading history is possible.
  QScrollBar* bar = event_view_->verticalScrollBar();
  connect(bar, &QScrollBar::valueChanged, this,
          [this, bar](int value) { follow_log_ = value >= bar->maximum(); });
  error_label_ = new QLabel;
  error_label_->setObjectName(QStringLiteral("error_label"));
  error_label_->setStyleSheet(QStringLiteral("color: #b00020; font-weight: bold;"));
  error_label_->setWordWrap(true);
  error_label_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  error_label_->hide();
  auto* log_pane = new QWidget;
  auto* log_layout = new QVBoxLayout(log_pane);
  log_layout->setContentsMargins(0, 0, 0, 0);
  log_layout->addWidget(error_label_);
  log_layout->addWidget(event_view_, 1);

  query_panel_ = new QueryPanel;
  connect(query_panel_, &QueryPanel::goalEntered, controller_, &ReplayController::setQuery);

  addDock(tr("Anchors (permanent world model)"), QStringLiteral("anchor_dock"), anchor_view_,
          Qt::BottomDockWidgetArea);
  QDockWidget* log_dock =
      addDock(tr("Event log"), QStringLiteral("event_dock"), log_pane, Qt::BottomDockWidgetArea);
  QDockWidget* query_dock = addDock(tr("Reasoner query"), QStringLiteral("query_dock"),
                                    query_panel_, Qt::BottomDockWidgetArea);
  splitDockWidget(log_dock, query_dock, Qt::Horizontal);
  // The map and the 3-D view share the right column; the camera view keeps most of the width.
  resizeDocks({map_dock, scene_dock}, {1, 1}, Qt::Vertical);
  resizeDocks({map_dock}, {520}, Qt::Horizontal);
  resizeDocks({log_dock}, {300}, Qt::Vertical);

  timeline_ = new TimelineWidget;
  timeline_->setObjectName(QStringLiteral("timeline"));
  timeline_->setFrameCount(controller_->frameCount());
  auto* timeline_bar = new QToolBar(tr("Timeline"));
  timeline_bar->setObjectName(QStringLiteral("timeline_toolbar"));
  timeline_bar->addWidget(timeline_);
  addToolBar(Qt::BottomToolBarArea, timeline_bar);

  connect(camera_view_, &CameraView::anchorClicked, this, &MainWindow::selectAnchor);
  connect(map_view_, &MapView::anchorClicked, this, &MainWindow::selectAnchor);
  connect(timeline_, &TimelineWidget::frameRequested, this, &MainWindow::showFrame);
  connect(timeline_, &TimelineWidget::aheadRequested, this, &MainWindow::seekAhead);
}

void MainWindow::createStatusBar() {
  // Matcher descriptions can be long; the label elides so frame and time always stay readable.
  matcher_label_ = new ElidedLabel(45);
  matcher_label_->setFullText(
      tr("Matcher: %1").arg(QString::fromStdString(controller_->matcherDescription())));
  pace_label_ = new QLabel;
  pace_label_->setObjectName(QStringLiteral("pace_label"));
  pace_label_->setToolTip(
      tr("Milliseconds per pipeline stage of the shown frame, and frames "
         "processed per second"));
  frame_label_ = new QLabel(tr("Frame 0 / %1").arg(controller_->frameCount()));
  time_label_ = new QLabel(tr("t = %1 s").arg(0.0, 0, 'f', 3));
  // Fixed widths, so the labels do not jitter as the numbers change.
  const QFontMetrics metrics = statusBar()->fontMetrics();
  frame_label_->setMinimumWidth(metrics.horizontalAdvance(tr("Frame 00000 / 00000")) + 8);
  time_label_->setMinimumWidth(metrics.horizontalAdvance(tr("t = 00000.000 s")) + 8);
  statusBar()->addPermanentWidget(pace_label_);
  statusBar()->addPermanentWidget(matcher_label_);
  statusBar()->addPermanentWidget(frame_label_);
  statusBar()->addPermanentWidget(time_label_);
}

void MainWindow::connectController() {
  connect(controller_, &ReplayController::snapshotReady, this, &MainWindow::onSnapshot);
  connect(controller_, &ReplayController::playingChanged, this, &MainWindow::onPlayingChanged);
  connect(controller_, &ReplayController::finished, this, &MainWindow::onFinished);
  connect(controller_, &ReplayController::failed, this, &MainWindow::onFailed);
  connect(controller_, &ReplayController::queryAnswered, query_panel_, &QueryPanel::showAnswers);
  connect(controller_, &ReplayController::matcherChanged, this, [this](const QString& description) {
    matcher_label_->setFullText(tr("Matcher: %1").arg(description));
  });
  onPlayingChanged(controller_->isPlaying());
}

QString MainWindow::matcherLabelText() const {
  return matcher_label_->fullText();
}
QString MainWindow::frameLabelText() const {
  return frame_label_->text();
}
QString MainWindow::timeLabelText() const {
  return time_label_->text();
}
QString MainWindow::paceLabelText() const {
  return pace_label_->text();
}
void MainWindow::askQuery(const QString& goal) {
  query_panel_->ask(goal);
}

QStringList MainWindow::queryAnswers() const {
  return query_panel_->answers();
}
QString MainWindow::queryError() const {
  return query_panel_->error();
}

void MainWindow::showShortcuts() {
  auto* dialog = new ShortcutsDialog(findChildren<QAction*>(), this);
  dialog->setObjectName(QStringLiteral("shortcuts_dialog"));
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  dialog->open();
}

void MainWindow::showAbout() {
  // open(), not exec(): window-modal without a nested event loop.
  auto* box = new QMessageBox(
      QMessageBox::Information, tr("About anchorlab"),
      tr("<b>anchorlab %1</b><p>Perceptual anchoring with relational object tracking, after "
         "Persson, Zuidberg Dos Martires, Loutfi and De Raedt, <i>Semantic Relational Object "
         "Tracking</i> (IEEE TCDS 2019).</p>")
          .arg(QString::fromLatin1(versionString())),
      QMessageBox::Ok, this);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
}

}  // namespace anchorlab::ui
