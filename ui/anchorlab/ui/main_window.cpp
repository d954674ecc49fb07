#include <QAction>
#include <QComboBox>
#include <QHeaderView>
#include <QKeySequence>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMenuBar>
#include <QMessageBox>
#include <QScrollBar>
#include <QSignalBlocker>
#include <QSortFilterProxyModel>
#include <QSplitter>
#include <QStatusBar>
#include <QStyle>
#include <QTableView>
#include <QToolBar>
#include <QVBoxLayout>

#include <anchorlab/common/version.hpp>
#include <anchorlab/ui/anchor_table_model.hpp>
#include <anchorlab/ui/elided_label.hpp>
#include <anchorlab/ui/event_log_model.hpp>
#include <anchorlab/ui/main_window.hpp>
#include <anchorlab/ui/replay_controller.hpp>

namespace anchorlab::ui {
namespace {

/// A pane: a caption over its content, so the split view explains itself.
QWidget* captioned(const QString& caption, QWidget* content, QWidget* extra = nullptr) {
  auto* pane = new QWidget;
  auto* layout = new QVBoxLayout(pane);
  layout->setContentsMargins(4, 4, 4, 0);
  layout->setSpacing(2);
  auto* label = new QLabel(caption);
  QFont font = label->font();
  font.setBold(true);
  label->setFont(font);
  layout->addWidget(label);
  if (extra != nullptr) {
    layout->addWidget(extra);
  }
  layout->addWidget(content, 1);
  return pane;
}

QTableView* makeTableView() {
  auto* view = new QTableView;
  view->setSelectionBehavior(QAbstractItemView::SelectRows);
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

}  // namespace

MainWindow::MainWindow(ReplayController* controller, QWidget* parent)
    : QMainWindow(parent),
      controller_(controller),
      anchor_model_(new AnchorTableModel(this)),
      event_model_(new EventLogModel(EventLogModel::kDefaultMaxRows, this)) {
  Q_ASSERT(controller_ != nullptr);
  registerSnapshotMetaType();
  setWindowTitle(QStringLiteral("anchorlab"));
  resize(1100, 720);

  render_timer_.setSingleShot(true);
  render_timer_.setInterval(kRenderIntervalMs);
  connect(&render_timer_, &QTimer::timeout, this, &MainWindow::render);

  createActions();
  createCentralWidgets();
  createStatusBar();
  connectController();
}

MainWindow::~MainWindow() = default;

void MainWindow::createActions() {
  auto* file_menu = menuBar()->addMenu(tr("&File"));
  QAction* quit = file_menu->addAction(tr("&Quit"), this, &QWidget::close);
  quit->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Q));

  play_action_ = new QAction(style()->standardIcon(QStyle::SP_MediaPlay), tr("Play"), this);
  play_action_->setObjectName(QStringLiteral("play_action"));
  play_action_->setCheckable(true);
  play_action_->setShortcut(QKeySequence(Qt::Key_Space));
  play_action_->setToolTip(tr("Play / pause (Space)"));
  connect(play_action_, &QAction::triggered, this, &MainWindow::togglePlay);

  step_action_ = new QAction(style()->standardIcon(QStyle::SP_MediaSkipForward), tr("Step"), this);
  step_action_->setObjectName(QStringLiteral("step_action"));
  step_action_->setShortcuts({QKeySequence(Qt::Key_Right), QKeySequence(Qt::Key_Period)});
  step_action_->setToolTip(tr("One frame while paused (Right, .)"));
  connect(step_action_, &QAction::triggered, controller_, &ReplayController::step);

  restart_action_ =
      new QAction(style()->standardIcon(QStyle::SP_MediaSkipBackward), tr("Restart"), this);
  restart_action_->setObjectName(QStringLiteral("restart_action"));
  restart_action_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
  restart_action_->setToolTip(tr("Start over at frame 0 with new anchors (Ctrl+R)"));
  connect(restart_action_, &QAction::triggered, this, &MainWindow::onRestart);

  speed_box_ = new QComboBox;
  speed_box_->setObjectName(QStringLiteral("speed_box"));
  speed_box_->setToolTip(tr("Replay speed relative to stream time"));
  speed_box_->addItem(tr("0.5×"), 0.5);
  speed_box_->addItem(tr("1×"), 1.0);
  speed_box_->addItem(tr("2×"), 2.0);
  speed_box_->addItem(tr("4×"), 4.0);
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

  auto* replay_menu = menuBar()->addMenu(tr("&Replay"));
  replay_menu->addActions({play_action_, step_action_, restart_action_});

  auto* toolbar = addToolBar(tr("Replay"));
  toolbar->setObjectName(QStringLiteral("replay_toolbar"));
  toolbar->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  toolbar->addActions({play_action_, step_action_, restart_action_});
  toolbar->addSeparator();
  toolbar->addWidget(new QLabel(tr(" Speed ")));
  toolbar->addWidget(speed_box_);

  auto* help_menu = menuBar()->addMenu(tr("&Help"));
  help_menu->addAction(tr("&About anchorlab"), this, &MainWindow::showAbout);
}

void MainWindow::createCentralWidgets() {
  anchor_proxy_ = new QSortFilterProxyModel(this);
  anchor_proxy_->setSourceModel(anchor_model_);
  anchor_proxy_->setSortRole(Qt::UserRole);
  anchor_view_ = makeTableView();
  anchor_view_->setModel(anchor_proxy_);
  anchor_view_->setSortingEnabled(true);
  // Creation order until the user clicks a header.
  anchor_view_->horizontalHeader()->setSortIndicator(-1, Qt::AscendingOrder);
  // Few rows, so fitting every column to its contents is cheap and nothing is ever truncated.
  anchor_view_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  anchor_view_->horizontalHeader()->setStretchLastSection(false);

  event_view_ = makeTableView();
  event_view_->setModel(event_model_);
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

  error_label_ = new QLabel;
  error_label_->setStyleSheet(QStringLiteral("color: #b00020; font-weight: bold;"));
  error_label_->setWordWrap(true);
  error_label_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  error_label_->hide();

  // The reasoner's query box: a goal, answered with probabilities after every frame.
  query_box_ = new QLineEdit;
  query_box_->setObjectName(QStringLiteral("query_box"));
  query_box_->setPlaceholderText(tr("Ask the reasoner, e.g. under(block-1, C), then Enter"));
  query_box_->setClearButtonEnabled(true);
  query_answers_ = new QListWidget;
  query_answers_->setObjectName(QStringLiteral("query_answers"));
  query_error_ = new QLabel;
  query_error_->setStyleSheet(QStringLiteral("color: #b00020;"));
  query_error_->setWordWrap(true);
  query_error_->hide();
  auto* query_panel = new QWidget;
  auto* query_layout = new QVBoxLayout(query_panel);
  query_layout->setContentsMargins(0, 0, 0, 0);
  query_layout->addWidget(query_box_);
  query_layout->addWidget(query_answers_);
  query_layout->addWidget(query_error_);
  connect(query_box_, &QLineEdit::returnPressed, this,
          [this] { controller_->setQuery(query_box_->text()); });

  auto* splitter = new QSplitter(Qt::Vertical);
  splitter->addWidget(captioned(tr("Anchors (permanent world model)"), anchor_view_));
  splitter->addWidget(captioned(tr("Event log"), event_view_, error_label_));
  splitter->addWidget(captioned(tr("Reasoner query (probability, answer)"), query_panel));
  // A handful of anchors, many events: give the log the larger share.
  splitter->setStretchFactor(0, 2);
  splitter->setStretchFactor(1, 3);
  splitter->setStretchFactor(2, 1);
  splitter->setChildrenCollapsible(false);
  setCentralWidget(splitter);

  // Follow the newest row only while the user is at the bottom, so reading history is possible.
  QScrollBar* bar = event_view_->verticalScrollBar();
  connect(bar, &QScrollBar::valueChanged, this,
          [this, bar](int value) { follow_log_ = value >= bar->maximum(); });
}

void MainWindow::onQueryAnswered(const QString& goal, const QStringList& answers,
                                 const QString& error) {
  if (goal != query_box_->text().trimmed()) {
    return;  // an answer to a goal the user has since changed
  }
  query_answers_->clear();
  query_answers_->addItems(answers);
  if (answers.isEmpty() && error.isEmpty()) {
    query_answers_->addItem(tr("(no answer: probability 0)"));
  }
  query_error_->setText(error);
  query_error_->setVisible(!error.isEmpty());
}

QStringList MainWindow::queryAnswers() const {
  QStringList answers;
  for (int i = 0; i < query_answers_->count(); ++i) {
    answers << query_answers_->item(i)->text();
  }
  return answers;
}

QString MainWindow::queryError() const {
  return query_error_->text();
}

void MainWindow::createStatusBar() {
  // Matcher descriptions can be long; the label elides so frame and time always stay readable.
  matcher_label_ = new ElidedLabel(45);
  matcher_label_->setFullText(
      tr("Matcher: %1").arg(QString::fromStdString(controller_->matcherDescription())));
  frame_label_ = new QLabel(tr("Frame 0 / %1").arg(controller_->frameCount()));
  time_label_ = new QLabel(tr("t = %1 s").arg(0.0, 0, 'f', 3));
  // Fixed widths, so the labels do not jitter as the numbers change.
  const QFontMetrics metrics = statusBar()->fontMetrics();
  const QString widest_total = QString::number(controller_->frameCount()).fill('0');
  frame_label_->setMinimumWidth(metrics.horizontalAdvance(tr("Frame %1 / %1").arg(widest_total)) +
                                8);
  time_label_->setMinimumWidth(metrics.horizontalAdvance(tr("t = 00000.000 s")) + 8);
  statusBar()->addPermanentWidget(matcher_label_);
  statusBar()->addPermanentWidget(frame_label_);
  statusBar()->addPermanentWidget(time_label_);
}

void MainWindow::connectController() {
  connect(controller_, &ReplayController::snapshotReady, this, &MainWindow::onSnapshot);
  connect(controller_, &ReplayController::playingChanged, this, &MainWindow::onPlayingChanged);
  connect(controller_, &ReplayController::finished, this, &MainWindow::onFinished);
  connect(controller_, &ReplayController::failed, this, &MainWindow::onFailed);
  connect(controller_, &ReplayController::queryAnswered, this, &MainWindow::onQueryAnswered);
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

void MainWindow::onSnapshot(const SnapshotPtr& snapshot) {
  if (!snapshot) {
    return;
  }
  // Events of every frame; the rest only for the newest, on the render timer.
  event_model_->appendEvents(snapshot->events);
  latest_ = snapshot;
  rendered_latest_ = false;
  if (!render_timer_.isActive()) {
    render_timer_.start();
  }
}

void MainWindow::render() {
  if (follow_log_) {
    event_view_->scrollToBottom();
  }
  if (!latest_ || rendered_latest_) {
    return;
  }
  rendered_latest_ = true;
  const pipeline::Snapshot& s = *latest_;
  anchor_model_->setSnapshot(s);
  // ResizeToContents alone does not re-measure when rows change; few rows, so this is cheap.
  anchor_view_->resizeColumnsToContents();
  matcher_label_->setFullText(tr("Matcher: %1").arg(QString::fromStdString(s.matcher)));
  const std::size_t total = s.frame_total > 0 ? s.frame_total : controller_->frameCount();
  // Frames processed so far, so the last frame reads "Frame N / N".
  frame_label_->setText(tr("Frame %1 / %2").arg(s.frame + 1).arg(total));
  time_label_->setText(tr("t = %1 s").arg(s.time_s, 0, 'f', 3));
}

void MainWindow::onPlayingChanged(bool playing) {
  const QSignalBlocker blocker(play_action_);
  play_action_->setChecked(playing);
  play_action_->setText(playing ? tr("Pause") : tr("Play"));
  play_action_->setIcon(
      style()->standardIcon(playing ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
}

void MainWindow::togglePlay() {
  // The check mark follows the controller's report (onPlayingChanged), not the click.
  const bool playing = controller_->isPlaying();
  {
    const QSignalBlocker blocker(play_action_);
    play_action_->setChecked(playing);
  }
  if (playing) {
    controller_->pause();
  } else {
    controller_->play();
  }
}

void MainWindow::onFinished() {
  play_action_->setEnabled(false);
  step_action_->setEnabled(false);
  statusBar()->showMessage(tr("End of the sequence (Ctrl+R restarts)"));
}

void MainWindow::onFailed(const QString& message) {
  // Never a modal dialog: the failure stays visible without blocking anything (or any test).
  error_text_ = message;
  play_action_->setEnabled(false);
  step_action_->setEnabled(false);
  statusBar()->showMessage(tr("Replay failed: %1").arg(message));
  error_label_->setText(tr("Replay failed: %1 (Restart with Ctrl+R)").arg(message));
  error_label_->show();
}

void MainWindow::onRestart() {
  controller_->restart();
  // The controller drops the old run's pending snapshots, so the views can start empty now.
  render_timer_.stop();
  latest_.reset();
  rendered_latest_ = true;
  anchor_model_->clear();
  event_model_->clear();
  error_text_.clear();
  error_label_->hide();
  statusBar()->clearMessage();
  play_action_->setEnabled(true);
  step_action_->setEnabled(true);
  frame_label_->setText(tr("Frame 0 / %1").arg(controller_->frameCount()));
  time_label_->setText(tr("t = %1 s").arg(0.0, 0, 'f', 3));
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
