// The main window's annotation wiring (the paper's Fig. 3): freeze, a click on a segment, its
// best anchors in the annotation panel, the person's choice, undo / redo and the queue of
// uncertain decisions. The decisions themselves are made on the worker
// (pipeline::AnnotationSession); construction and playback are in main_window.cpp and
// main_window_playback.cpp.

#include <cmath>
#include <limits>

#include <QAction>
#include <QDateTime>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QMenuBar>
#include <QStatusBar>

#include <anchorlab/pipeline/class_labels.hpp>
#include <anchorlab/ui/annotation_panel.hpp>
#include <anchorlab/ui/camera_view.hpp>
#include <anchorlab/ui/event_log_model.hpp>
#include <anchorlab/ui/main_window.hpp>
#include <anchorlab/ui/replay_controller.hpp>
#include <anchorlab/ui/timeline_widget.hpp>
#include <anchorlab/ui/training_dialog.hpp>

namespace anchorlab::ui {

void MainWindow::createAnnotation() {
  annotation_panel_ = new AnnotationPanel;
  annotation_panel_->setObjectName(QStringLiteral("annotation_panel"));
  auto* dock = new QDockWidget(tr("Annotation"), this);
  dock->setObjectName(QStringLiteral("annotation_dock"));
  dock->setWidget(annotation_panel_);
  addDockWidget(Qt::BottomDockWidgetArea, dock);
  QDockWidget* query_dock = findChild<QDockWidget*>(QStringLiteral("query_dock"));
  tabifyDockWidget(query_dock, dock);
  query_dock->raise();  // freezing raises the annotation tab

  auto* menu = menuBar()->addMenu(tr("&Annotate"));
  menu->addAction(tr("&Label store…"), this, &MainWindow::chooseStoreFile);
  menu->addAction(tr("&Export labels as CSV…"), this, [this] {
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Export the labels as"), QStringLiteral("labels.csv"), tr("CSV (*.csv)"));
    if (!path.isEmpty()) {
      controller_->exportLabels(path);
    }
  });
  menu->addAction(tr("&Import labels from CSV…"), this, [this] {
    const QString path =
        QFileDialog::getOpenFileName(this, tr("Import labels"), QString(), tr("CSV (*.csv)"));
    if (!path.isEmpty()) {
      controller_->importLabels(path);
    }
  });
  menu->addAction(tr("&Merge another label store…"), this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Merge a label store"), QString(),
                                                      tr("Label stores (*.sqlite *.db)"));
    if (!path.isEmpty()) {
      controller_->mergeLabels(path);
    }
  });
  menu->addSeparator();
  menu->addAction(findChild<QAction*>(QStringLiteral("freeze_action")));
  const auto add = [&](const char* name, const QString& text, const QKeySequence& key,
                       const QString& tip, auto slot) {
    auto* action = new QAction(text, this);
    action->setObjectName(QString::fromLatin1(name));
    action->setShortcut(key);
    action->setToolTip(tip);
    connect(action, &QAction::triggered, this, slot);
    menu->addAction(action);
    return action;
  };
  add("new_object_action", tr("New object"), QKeySequence(Qt::Key_N),
      tr("The selected segment is a new object: every pair 0, acquire (N)"),
      &MainWindow::chooseNewObject);
  add("set_class_action", tr("Set class of segment"), QKeySequence(Qt::Key_L),
      tr("Type or pick what the selected segment is (e.g. mug), Enter stores it (L)"), [this] {
        if (isFrozen() && !annotation_panel_->segment().isEmpty()) {
          annotation_panel_->focusClass();
        }
      });
  add("next_uncertain_action", tr("Next uncertain segment"), QKeySequence(Qt::Key_U),
      tr("Select the segment whose matcher score is nearest the boundary (U)"),
      &MainWindow::selectNextUncertain);
  add("undo_decision_action", tr("Undo decision"), QKeySequence(Qt::CTRL | Qt::Key_Z),
      tr("Remove the last decision's labels and revert its anchoring (Ctrl+Z)"),
      [this] { controller_->undoAnnotation(); });
  add("redo_decision_action", tr("Redo decision"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z),
      tr("Store the last undone decision again and re-apply it (Ctrl+Shift+Z)"),
      [this] { controller_->redoAnnotation(); });
  menu->addSeparator();
  add("train_action", tr("&Train matcher and classifier…"), QKeySequence(Qt::CTRL | Qt::Key_T),
      tr("Retrain the matcher from label stores' decisions, or the classifier from their class "
         "labels, and swap it in (Ctrl+T)"),
      [this] { showTrainingDialog(); });
  QMenu* choose = menu->addMenu(tr("Choose candidate"));
  for (int i = 1; i <= 9; ++i) {
    auto* action = new QAction(tr("Candidate %1").arg(i), this);
    action->setObjectName(QStringLiteral("choose_candidate_%1").arg(i));
    action->setShortcut(QKeySequence(Qt::Key_0 + i));
    action->setToolTip(tr("The selected segment is the %1-th candidate (%1)").arg(i));
    connect(action, &QAction::triggered, this, [this, i] { chooseCandidate(i - 1); });
    choose->addAction(action);
  }

  connect(annotation_panel_, &AnnotationPanel::candidateChosen, this, [this](const QString& id) {
    const CandidateList& shown = annotation_panel_->candidates();
    for (std::size_t i = 0; i < shown.size(); ++i) {
      if (QString::fromStdString(shown[i].anchor_id) == id) {
        chooseCandidate(static_cast<int>(i));
      }
    }
  });
  connect(annotation_panel_, &AnnotationPanel::newObjectChosen, this, &MainWindow::chooseNewObject);
  connect(annotation_panel_, &AnnotationPanel::classChosen, this, &MainWindow::chooseClass);
  connect(controller_, &ReplayController::pastFrameLabelled, this,
          &MainWindow::onPastFrameLabelled);
  connect(controller_, &ReplayController::classLabelled, this, &MainWindow::onClassLabelled);
  connect(controller_, &ReplayController::classifierChanged, this,
          [this](const QString& description) {
            statusBar()->showMessage(tr("Next frame classifies with: %1").arg(description), 8000);
          });
  connect(annotation_panel_, &AnnotationPanel::candidateQueryChanged, this,
          &MainWindow::requestCandidates);
  connect(annotation_panel_, &AnnotationPanel::undoRequested, controller_,
          &ReplayController::undoAnnotation);
  connect(annotation_panel_, &AnnotationPanel::redoRequested, controller_,
          &ReplayController::redoAnnotation);
  connect(annotation_panel_, &AnnotationPanel::nextUncertainRequested, this,
          &MainWindow::selectNextUncertain);
  connect(annotation_panel_, &AnnotationPanel::stopAtUncertainChanged, controller_,
          &ReplayController::setStopAtUncertain);
  connect(annotation_panel_, &AnnotationPanel::openStoreRequested, this,
          &MainWindow::chooseStoreFile);

  connect(camera_view_, &CameraView::perceptClicked, this, [this](const QString& percept_id) {
    if (isFrozen()) {
      selectSegment(percept_id);
    }
  });
  connect(camera_view_, &CameraView::backgroundClicked, this, [this] {
    // The paper's "click elsewhere": the selected segment is none of the candidates.
    if (isFrozen() && !annotation_panel_->segment().isEmpty()) {
      chooseNewObject();
    }
  });
  connect(controller_, &ReplayController::candidatesReady, this, &MainWindow::onCandidates);
  connect(controller_, &ReplayController::labelStoreMessage, annotation_panel_,
          &AnnotationPanel::showMessage);
  connect(controller_, &ReplayController::frameAnnotated, this, &MainWindow::onFrameAnnotated);
  connect(controller_, &ReplayController::stoppedAtUncertain, this,
          &MainWindow::onStoppedAtUncertain);
  connect(controller_, &ReplayController::annotationCountsChanged, annotation_panel_,
          &AnnotationPanel::setCounts);
  connect(controller_, &ReplayController::labelStoreOpened, this, [this](const QString& path) {
    label_store_path_ = path;
    annotation_panel_->setStore(path, annotator_);
    annotation_panel_->showMessage(tr("Label store open: freeze (F) and click a segment"));
  });
  connect(controller_, &ReplayController::annotationFailed, this, [this](const QString& message) {
    annotating_percept_.clear();
    annotation_panel_->showMessage(message, true);
  });
}

TrainingDialog* MainWindow::showTrainingDialog() {
  if (!training_dialog_) {
    training_dialog_ = new TrainingDialog(this);
    training_dialog_->setObjectName(QStringLiteral("training_dialog"));
    training_dialog_->setTrainingParams(training_params_);
    if (!label_store_path_.isEmpty()) {
      training_dialog_->addStore(label_store_path_);
    }
    connect(training_dialog_, &TrainingDialog::modelChosen, this,
            [this](std::shared_ptr<const anchoring::Matcher> matcher, const QString& description) {
              controller_->setMatcher(std::move(matcher));
              statusBar()->showMessage(tr("Next frame decides with: %1").arg(description), 8000);
            });
    connect(training_dialog_, &TrainingDialog::classifierChosen, this,
            [this](std::shared_ptr<const classification::Classifier> classifier,
                   const QString&) { controller_->setClassifier(std::move(classifier)); });
  }
  training_dialog_->show();
  training_dialog_->raise();
  return training_dialog_;
}

void MainWindow::openLabelStore(const QString& path, const QString& annotator) {
  annotator_ = annotator;
  const QString session = tr("%1 %2").arg(QString::fromStdString(controller_->sourceName()),
                                          QDateTime::currentDateTime().toString(Qt::ISODate));
  controller_->openLabelStore(path, annotator, session);
}

void MainWindow::chooseStoreFile() {
  const QString path = QFileDialog::getSaveFileName(
      this, tr("Label store (opened, or created when new)"), QDir::home().filePath("labels.sqlite"),
      tr("Label stores (*.sqlite *.db)"), nullptr, QFileDialog::DontConfirmOverwrite);
  if (!path.isEmpty()) {
    openLabelStore(path,
                   annotator_.isEmpty() ? qEnvironmentVariable("USER", "anonymous") : annotator_);
  }
}

bool MainWindow::isFrozen() const {
  return freeze_action_->isChecked();
}

void MainWindow::selectSegment(const QString& percept_id) {
  camera_view_->setSelectedPercept(percept_id);
  annotation_panel_->setSegment(percept_id);
  requestCandidates();
}

void MainWindow::requestCandidates() {
  const QString percept_id = annotation_panel_->segment();
  if (percept_id.isEmpty() || !shown_) {
    return;
  }
  controller_->requestCandidates(shown_->frame, percept_id, annotation_panel_->candidateCount(),
                                 annotation_panel_->windowS());
}

void MainWindow::onCandidates(const QString& percept_id, const CandidateList& candidates) {
  if (percept_id != annotation_panel_->segment() || !shown_) {
    return;  // an answer for a segment since deselected
  }
  annotation_panel_->showCandidates(candidates, *shown_, thumbnails_);
  annotation_panel_->showMessage(
      tr("Click the anchor %1 is, a number key, or N for a new object").arg(percept_id));
}

void MainWindow::chooseCandidate(int index) {
  const CandidateList& shown = annotation_panel_->candidates();
  if (!isFrozen() || !shown_ || index < 0 || index >= static_cast<int>(shown.size())) {
    return;
  }
  annotating_percept_ = annotation_panel_->segment();
  const double k = annotation_panel_->windowS();
  controller_->annotate(shown_->frame, annotating_percept_, shown,
                        QString::fromStdString(shown[static_cast<std::size_t>(index)].anchor_id),
                        k < 0.0 ? std::numeric_limits<double>::infinity() : k);
}

void MainWindow::chooseNewObject() {
  if (!isFrozen() || !shown_ || annotation_panel_->segment().isEmpty()) {
    return;
  }
  annotating_percept_ = annotation_panel_->segment();
  const double k = annotation_panel_->windowS();
  controller_->annotate(shown_->frame, annotating_percept_, annotation_panel_->candidates(), {},
                        k < 0.0 ? std::numeric_limits<double>::infinity() : k);
}

void MainWindow::onFrameAnnotated(const SnapshotPtr& snapshot) {
  history_.add(snapshot);  // replaces the frame's earlier snapshot
  latest_ = snapshot;
  if (annotated_frame_ != snapshot->frame) {
    annotated_segments_.clear();
    annotated_frame_ = snapshot->frame;
  }
  if (!annotating_percept_.isEmpty()) {
    annotated_segments_.insert(annotating_percept_);
  }
  for (const pipeline::PerceptOutcome& outcome : snapshot->percepts) {
    if (QString::fromStdString(outcome.percept_id) != annotating_percept_) {
      continue;
    }
    for (const anchoring::AnchoringEvent& event : snapshot->events) {
      if (event.percept_id == outcome.percept_id) {
        event_model_->appendEvents({event});
        timeline_->addEvents({event});
      }
    }
    annotation_panel_->showMessage(
        tr("%1 is %2 (%3); labels stored")
            .arg(annotating_percept_, QString::fromStdString(outcome.anchor_id),
                 QString::fromLatin1(anchoring::anchoringActionName(outcome.action))));
  }
  if (annotating_percept_.isEmpty()) {
    annotation_panel_->showMessage(tr("Frame %1 re-decided").arg(snapshot->frame + 1));
  }
  annotating_percept_.clear();
  camera_view_->setSelectedPercept({});
  annotation_panel_->setSegment({});
  showLive();
}

void MainWindow::onStoppedAtUncertain(qulonglong frame, const QString& percept_id) {
  // The queue of uncertain decisions: freeze on the frame and select the segment.
  freeze_action_->setChecked(true);
  toggleFreeze();
  annotation_panel_->showMessage(
      tr("Stopped at frame %1: %2's pair scored near the boundary").arg(frame + 1).arg(percept_id));
  selectSegment(percept_id);
}

void MainWindow::selectNextUncertain() {
  if (!isFrozen() || !shown_) {
    return;
  }
  QString closest;
  double closest_score = std::numeric_limits<double>::infinity();
  for (const anchoring::AnchoringEvent& event : shown_->events) {
    const QString percept = QString::fromStdString(event.percept_id);
    const bool annotated =
        annotated_frame_ == shown_->frame && annotated_segments_.contains(percept);
    if (event.pair && !percept.isEmpty() && std::abs(event.pair->score) < closest_score &&
        percept != annotation_panel_->segment() && !annotated) {
      closest_score = std::abs(event.pair->score);
      closest = QString::fromStdString(event.percept_id);
    }
  }
  if (closest.isEmpty()) {
    annotation_panel_->showMessage(tr("No segment left to annotate in this frame"));
    return;
  }
  selectSegment(closest);
}

void MainWindow::chooseClass(const QString& label) {
  const QString percept_id = annotation_panel_->segment();
  if (!isFrozen() || !shown_ || percept_id.isEmpty() || label.isEmpty()) {
    return;
  }
  const std::optional<classification::LabelledSegment> segment =
      pipeline::segmentOfPercept(*shown_, percept_id.toStdString(), label.toStdString());
  if (!segment) {
    annotation_panel_->showMessage(
        tr("No image of %1 in this frame: a class label needs the segment's pixels")
            .arg(percept_id),
        true);
    return;
  }
  try {
    controller_->labelClass(
        pipeline::classLabelOf(*segment, percept_id.toStdString(), shown_->time_s, {}, {}));
  } catch (const std::exception& e) {
    annotation_panel_->showMessage(QString::fromUtf8(e.what()), true);
  }
}

void MainWindow::onClassLabelled(const QString& percept_id, const QString& label) {
  if (!given_classes_.contains(label)) {
    given_classes_.append(label);
  }
  onFrozenFrameShown();
  annotation_panel_->showMessage(
      tr("%1 is a %2: class label stored. Train the classifier from the store to use it "
         "(Annotate ▸ Train matcher and classifier…, Ctrl+T)")
          .arg(percept_id, label));
}

void MainWindow::onPastFrameLabelled(qulonglong frame, const QString& percept_id,
                                     const QString& correction) {
  annotating_percept_.clear();
  camera_view_->setSelectedPercept({});
  annotation_panel_->setSegment({});
  const QString stored =
      tr("Labels of %1 in frame %2 stored with that frame's similarities.").arg(percept_id).arg(
          frame + 1);
  annotation_panel_->showMessage(
      correction.isEmpty()
          ? tr("%1 The anchors since are not re-decided: retrain the matcher (Ctrl+T) to apply "
               "the correction")
                .arg(stored)
          : tr("%1 The anchors since are not re-decided; from the next frame on, %2").arg(
                stored, correction));
}

void MainWindow::onFrozenFrameShown() {
  if (!shown_) {
    return;
  }
  if (annotation_frame_ != shown_->frame) {
    annotation_frame_ = shown_->frame;
    camera_view_->setSelectedPercept({});
    annotation_panel_->setFrozen(true, shown_->frame + 1, latest_ ? latest_->frame + 1 : 0);
  }
  QStringList classes;
  for (const pipeline::AnchorSummary& anchor : shown_->anchors) {
    classes.append(QString::fromStdString(anchor.class_label));
  }
  classes.append(given_classes_);
  classes.removeDuplicates();
  classes.sort();
  annotation_panel_->setKnownClasses(classes);
}

}  // namespace anchorlab::ui
