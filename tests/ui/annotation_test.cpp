// Annotation through the widgets (the paper's Fig. 3): freeze, click a segment in the camera
// view, choose a candidate in the panel; the label store's row holds the similarities the core
// computed; undo removes it; the queue of uncertain decisions stops the replay.

#include <memory>

#include <QAction>
#include <QComboBox>
#include <QLabel>
#include <QFile>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableView>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <gtest/gtest.h>

#include <anchorlab/learning/label_store.hpp>
#include <anchorlab/pipeline/class_labels.hpp>
#include <anchorlab/pipeline/matcher_choice.hpp>
#include <anchorlab/pipeline/scenario_source.hpp>
#include <anchorlab/sim/builtin_scenarios.hpp>
#include <anchorlab/ui/annotation_panel.hpp>
#include <anchorlab/ui/camera_view.hpp>
#include <anchorlab/ui/main_window.hpp>
#include <anchorlab/ui/replay_controller.hpp>
#include <anchorlab/ui/training_dialog.hpp>

#include "label_store_support.hpp"
#include "replay_test_support.hpp"
#include "shell_game_support.hpp"
#include "support/synthetic_pairs.hpp"

namespace anchorlab::ui {
namespace {

using test::kTimeoutMs;

/// The window on the shipped shell game (true masks, the shipped matcher, no reasoner) with a
/// new label store.
struct AnnotatedWindow {
  AnnotatedWindow()
      : controller(test::shellGameSource(), {}, pipeline::chooseMatcher("default", {}), 0.0),
        window(&controller),
        store_path(dir.filePath(QStringLiteral("labels.sqlite"))) {
    window.show();
    QSignalSpy opened(&controller, &ReplayController::labelStoreOpened);
    window.openLabelStore(store_path, QStringLiteral("ada"));
    EXPECT_TRUE(opened.wait(kTimeoutMs));
  }

  QAction* action(const char* name) { return window.findChild<QAction*>(QString(name)); }
  AnnotationPanel& panel() { return *window.annotationPanel(); }
  QTableWidget& table() { return *panel().findChild<QTableWidget*>("candidate_table"); }

  /// Plays until `time_s`, then freezes, and waits until the frozen frame is shown.
  void playAndFreeze(double time_s) {
    controller.play();
    ASSERT_TRUE(QTest::qWaitFor(
        [&] { return window.latestSnapshot() && window.latestSnapshot()->time_s >= time_s; },
        kTimeoutMs * 3));
    action("freeze_action")->trigger();
    ASSERT_TRUE(QTest::qWaitFor([&] { return !controller.isPlaying(); }, kTimeoutMs));
    QTest::qWait(3 * MainWindow::kRenderIntervalMs);
    ASSERT_EQ(window.shownSnapshot(), window.latestSnapshot());
  }

  /// Clicks in the middle of the segment of the shown frame's percept `index`.
  QString clickSegment(std::size_t index) {
    const SnapshotPtr frozen = window.shownSnapshot();
    const pipeline::PerceptOutline& outline = frozen->view->outlines.at(index);
    const QPointF centre((outline.box.x + outline.box.br().x) / 2.0,
                         (outline.box.y + outline.box.br().y) / 2.0);
    CameraView& camera = *window.cameraView();
    const QPoint at = camera.imageToWidget(centre).toPoint();
    EXPECT_EQ(camera.perceptAt(at).toStdString(), outline.percept_id);
    QTest::mouseClick(&camera, Qt::LeftButton, Qt::NoModifier, at);
    return QString::fromStdString(outline.percept_id);
  }

  std::vector<learning::LabelRow> storedRows() const {
    return learning::LabelStore::open(store_path.toStdString()).rows();
  }

  QTemporaryDir dir;
  ReplayController controller;
  MainWindow window;
  QString store_path;
};

TEST(Annotation, ChoosingACandidateStoresThePairAndUndoRemovesIt) {
  AnnotatedWindow f;
  f.playAndFreeze(1.0);
  ASSERT_TRUE(f.window.isFrozen());
  const SnapshotPtr frozen = f.window.latestSnapshot();
  // A percept the matcher re-acquired: it has anchors to choose from.
  std::size_t index = 0;
  while (frozen->percepts.at(index).action != anchoring::AnchoringAction::kReacquire) {
    ++index;
  }
  const QString percept = f.clickSegment(index);
  EXPECT_EQ(f.window.cameraView()->selectedPercept(), percept);
  EXPECT_EQ(f.panel().segment(), percept);
  ASSERT_TRUE(QTest::qWaitFor([&] { return f.table().rowCount() > 0; }, kTimeoutMs));
  const CandidateList shown = f.panel().candidates();
  ASSERT_GE(shown.size(), 2u) << "three cups and a block: several anchors to choose from";
  EXPECT_EQ(f.table().rowCount(), static_cast<int>(shown.size()));

  if (const QString grab = qEnvironmentVariable("ANCHORLAB_UI_GRAB_ANNOTATION"); !grab.isEmpty()) {
    f.window.grab().save(grab);  // for the README's screenshot, taken under Xvfb
  }
  // The person picks the second candidate (not the matcher's choice).
  const std::string chosen = shown[1].anchor_id;
  QSignalSpy annotated(&f.controller, &ReplayController::frameAnnotated);
  QTest::mouseClick(f.table().viewport(), Qt::LeftButton, Qt::NoModifier,
                    f.table().visualItemRect(f.table().item(1, 1)).center());
  ASSERT_TRUE(annotated.wait(kTimeoutMs));
  const SnapshotPtr redecided = f.window.latestSnapshot();
  EXPECT_EQ(redecided->frame, frozen->frame);
  EXPECT_EQ(redecided->percepts.at(index).anchor_id, chosen);
  EXPECT_EQ(f.window.history().find(frozen->frame), redecided);

  // One row per candidate shown, the chosen pair 1, each with the core's similarities.
  const std::vector<learning::LabelRow> rows = f.storedRows();
  ASSERT_EQ(rows.size(), shown.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].anchor_id, shown[i].anchor_id);
    EXPECT_EQ(rows[i].similarities, shown[i].similarities);
    EXPECT_EQ(rows[i].label, shown[i].anchor_id == chosen ? 1 : 0);
    EXPECT_EQ(rows[i].percept_id, percept.toStdString());
    EXPECT_EQ(rows[i].annotator, "ada");
    EXPECT_DOUBLE_EQ(rows[i].frame_time_s, frozen->time_s);
    EXPECT_DOUBLE_EQ(rows[i].k_s, f.panel().windowS());
  }
  // The re-acquire the annotation made computed the same pair again, independently.
  for (const anchoring::AnchoringEvent& event : redecided->events) {
    if (event.percept_id == percept.toStdString()) {
      ASSERT_TRUE(event.pair.has_value());
      EXPECT_EQ(event.pair->similarities, shown[1].similarities);
    }
  }
  EXPECT_TRUE(f.panel().countsText().contains(QStringLiteral("1 decisions")));

  // Undo: the rows go, and the percept is the matcher's again.
  f.action("undo_decision_action")->trigger();
  ASSERT_TRUE(annotated.wait(kTimeoutMs));
  EXPECT_TRUE(f.storedRows().empty());
  EXPECT_EQ(f.window.latestSnapshot()->percepts.at(index).anchor_id,
            frozen->percepts.at(index).anchor_id);
  // Redo stores it again.
  f.action("redo_decision_action")->trigger();
  ASSERT_TRUE(annotated.wait(kTimeoutMs));
  EXPECT_EQ(f.storedRows().size(), shown.size());

  // The open store exports as CSV, and a CSV imports back (all its decisions again).
  QSignalSpy message(&f.controller, &ReplayController::labelStoreMessage);
  const QString csv = f.dir.filePath(QStringLiteral("labels.csv"));
  f.controller.exportLabels(csv);
  ASSERT_TRUE(message.wait(kTimeoutMs));
  EXPECT_FALSE(message.at(0).at(1).toBool()) << message.at(0).at(0).toString().toStdString();
  f.controller.importLabels(csv);
  ASSERT_TRUE(message.wait(kTimeoutMs));
  EXPECT_TRUE(message.at(1).at(0).toString().startsWith(QStringLiteral("imported 1 decisions")));
  EXPECT_EQ(f.storedRows().size(), 2 * shown.size());
  f.controller.mergeLabels(f.store_path);
  ASSERT_TRUE(message.wait(kTimeoutMs));
  EXPECT_TRUE(message.at(2).at(1).toBool());  // a store cannot merge into itself
}

TEST(Annotation, NewObjectLabelsEveryPairZeroAndAcquires) {
  AnnotatedWindow f;
  f.playAndFreeze(1.0);
  const SnapshotPtr frozen = f.window.latestSnapshot();
  const QString percept = f.clickSegment(0);
  ASSERT_TRUE(QTest::qWaitFor([&] { return f.table().rowCount() > 0; }, kTimeoutMs));
  const std::size_t shown = f.panel().candidates().size();
  QSignalSpy annotated(&f.controller, &ReplayController::frameAnnotated);
  QTest::keyClick(&f.window, Qt::Key_N);
  ASSERT_TRUE(annotated.wait(kTimeoutMs));
  const auto rows = f.storedRows();
  ASSERT_EQ(rows.size(), shown);
  for (const learning::LabelRow& row : rows) {
    EXPECT_EQ(row.label, 0);
  }
  const pipeline::PerceptOutcome& outcome = f.window.latestSnapshot()->percepts.at(0);
  EXPECT_EQ(outcome.action, anchoring::AnchoringAction::kAcquire);
  EXPECT_EQ(f.window.latestSnapshot()->anchors.size(), frozen->anchors.size() + 1);
}

TEST(Annotation, NumberKeysChooseAndAStaleStoreIsRefused) {
  AnnotatedWindow f;
  f.playAndFreeze(0.5);
  f.clickSegment(0);
  ASSERT_TRUE(QTest::qWaitFor([&] { return f.table().rowCount() > 0; }, kTimeoutMs));
  const std::string first = f.panel().candidates()[0].anchor_id;
  QSignalSpy annotated(&f.controller, &ReplayController::frameAnnotated);
  QTest::keyClick(&f.window, Qt::Key_1);
  ASSERT_TRUE(annotated.wait(kTimeoutMs));
  EXPECT_EQ(f.storedRows().at(0).label, f.storedRows().at(0).anchor_id == first ? 1 : 0);

  // A file that is not a label store: a one-line reason, the store in use stays, file intact.
  const QString junk = f.dir.filePath(QStringLiteral("junk.sqlite"));
  {
    QFile file(junk);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
    file.write("not a database at all, just some text\n");
  }
  QSignalSpy failed(&f.controller, &ReplayController::annotationFailed);
  f.window.openLabelStore(junk, QStringLiteral("ada"));
  ASSERT_TRUE(failed.wait(kTimeoutMs));
  EXPECT_TRUE(failed.at(0).at(0).toString().contains(QStringLiteral("junk.sqlite")));
  QFile file(junk);
  ASSERT_TRUE(file.open(QIODevice::ReadOnly));
  EXPECT_EQ(file.readAll(), QByteArray("not a database at all, just some text\n"));
  EXPECT_TRUE(f.panel().message().contains(QStringLiteral("junk.sqlite")));

  // Esc unfreezes: the selection goes and the replay plays on.
  f.clickSegment(0);
  QTest::keyClick(&f.window, Qt::Key_Escape);
  EXPECT_FALSE(f.window.isFrozen());
  EXPECT_TRUE(f.panel().segment().isEmpty());
  EXPECT_TRUE(f.window.cameraView()->selectedPercept().isEmpty());
  EXPECT_TRUE(QTest::qWaitFor([&] { return f.controller.isPlaying(); }, kTimeoutMs));
}

TEST(Annotation, TheUncertainQueueStopsAtADecisionNearTheBoundary) {
  AnnotatedWindow f;
  QSignalSpy stopped(&f.controller, &ReplayController::stoppedAtUncertain);
  // A margin wider than any score: the first frame with a pair stops.
  f.controller.setStopAtUncertain(true, 1000.0);
  f.controller.play();
  ASSERT_TRUE(stopped.wait(kTimeoutMs));
  ASSERT_TRUE(QTest::qWaitFor([&] { return !f.panel().segment().isEmpty(); }, kTimeoutMs));
  EXPECT_TRUE(f.window.isFrozen());
  EXPECT_EQ(f.panel().segment(), stopped.at(0).at(1).toString());
  EXPECT_EQ(f.window.latestSnapshot()->frame, stopped.at(0).at(0).toULongLong());
}

// The rest of the loop: train on a generated store in the dialog the window opens, and the
// model chosen there decides the next frame.
TEST(Annotation, AModelTrainedInTheDialogDecidesTheNextFrame) {
  AnnotatedWindow f;
  f.playAndFreeze(0.5);
  const QString generated = f.dir.filePath(QStringLiteral("generated.sqlite"));
  anchorlab::test::writeStore(generated, anchorlab::test::syntheticPairs(400, 31));

  TrainingDialog* dialog = f.window.showTrainingDialog();
  ASSERT_NE(dialog, nullptr);
  ASSERT_TRUE(dialog->addStore(generated));
  QTest::mouseClick(dialog->findChild<QPushButton*>("train_button"), Qt::LeftButton);
  ASSERT_TRUE(QTest::qWaitFor([&] { return !dialog->isTraining() && dialog->resultCount() > 0; },
                              kTimeoutMs * 3));
  int knn_row = -1;
  for (int row = 0; row < dialog->resultCount(); ++row) {
    const learning::TrainingResult result = dialog->result(row);
    // The generated pairs separate well: every kind learns them (k-NN scored 0.92 here).
    EXPECT_GT(result.metrics.accuracy, 0.7) << anchoring::matcherKindName(result.kind);
    if (result.kind == anchoring::MatcherKind::kKnn &&
        result.feature_set == anchoring::FeatureSet::kWithTime) {
      knn_row = row;
    }
  }
  ASSERT_GE(knn_row, 0);
  auto* results = dialog->findChild<QTableView*>("results_table");
  results->selectRow(knn_row);
  if (const QString grab = qEnvironmentVariable("ANCHORLAB_UI_GRAB_TRAINING"); !grab.isEmpty()) {
    dialog->grab().save(grab);  // for the README's screenshot
  }
  const std::shared_ptr<const anchoring::LearnedMatcher> chosen = dialog->result(knn_row).matcher;
  QSignalSpy swapped(&f.controller, &ReplayController::matcherChanged);
  QTest::mouseClick(dialog->findChild<QPushButton*>("use_model_button"), Qt::LeftButton);
  ASSERT_TRUE(swapped.wait(kTimeoutMs));
  EXPECT_EQ(swapped.at(0).at(0).toString().toStdString(), chosen->description());
  EXPECT_TRUE(f.window.matcherLabelText().contains(QStringLiteral("k-NN")));

  // The next frame is decided by the new model: its description, and its scores on the pairs.
  const std::size_t before = f.window.latestSnapshot()->frame;
  f.action("step_action")->trigger();
  ASSERT_TRUE(
      QTest::qWaitFor([&] { return f.window.latestSnapshot()->frame == before + 1; }, kTimeoutMs));
  const SnapshotPtr next = f.window.latestSnapshot();
  EXPECT_EQ(next->matcher, chosen->description());
  std::size_t scored = 0;
  for (const anchoring::AnchoringEvent& event : next->events) {
    if (event.pair) {
      EXPECT_EQ(event.pair->score, chosen->score(event.pair->similarities));
      ++scored;
    }
  }
  EXPECT_GT(scored, 0u);
}

TEST(Annotation, ASegmentsClassIsStoredWithItsPatchAndUndoRemovesIt) {
  AnnotatedWindow f;
  f.playAndFreeze(1.0);
  const SnapshotPtr frozen = f.window.shownSnapshot();
  const QString percept = f.clickSegment(0);
  auto* class_box = f.panel().findChild<QComboBox*>("class_box");
  auto* set_class = f.panel().findChild<QPushButton*>("set_class_button");
  ASSERT_NE(class_box, nullptr);
  ASSERT_TRUE(set_class->isEnabled());
  // The anchors' classes are offered; the person types a name of their own.
  EXPECT_GE(class_box->findText(QStringLiteral("cup")), 0);
  f.action("set_class_action")->trigger();  // L: the focus goes to the class box
  QTest::keyClicks(class_box, QStringLiteral("espresso cup"));
  QSignalSpy labelled(&f.controller, &ReplayController::classLabelled);
  QTest::keyClick(class_box, Qt::Key_Return);
  ASSERT_TRUE(labelled.wait(kTimeoutMs));
  EXPECT_TRUE(f.panel().message().contains(QStringLiteral("espresso cup")));
  ASSERT_TRUE(QTest::qWaitFor(
      [&] { return f.panel().countsText().contains(QStringLiteral("1 class labels")); },
      kTimeoutMs));

  {
    const learning::LabelStore store = learning::LabelStore::open(f.store_path.toStdString());
    ASSERT_EQ(store.classLabelCount(), 1u);
    const learning::ClassLabel label = store.classLabels()[0];
    EXPECT_EQ(label.label, "espresso cup");
    EXPECT_EQ(label.percept_id, percept.toStdString());
    EXPECT_EQ(label.annotator, "ada");
    EXPECT_DOUBLE_EQ(label.frame_time_s, frozen->time_s);
    // The patch is the segment as the frame showed it: its box, its mask.
    const auto segments = pipeline::segmentsOfStore(store);
    ASSERT_EQ(segments.size(), 1u);
    const pipeline::PerceptOutline& outline = frozen->view->outlines.at(0);
    EXPECT_EQ(segments[0].bgr_patch.size(), outline.box.size());
    EXPECT_EQ(cv::countNonZero(segments[0].mask_patch), cv::countNonZero(outline.mask));
    EXPECT_EQ(store.decisionCount(), 0u);  // no match labels came with it
  }
  // The name is offered from now on.
  EXPECT_GE(class_box->findText(QStringLiteral("espresso cup")), 0);

  f.action("undo_decision_action")->trigger();
  ASSERT_TRUE(QTest::qWaitFor(
      [&] { return f.panel().countsText().contains(QStringLiteral("0 class labels")); },
      kTimeoutMs));
  EXPECT_EQ(learning::LabelStore::open(f.store_path.toStdString()).classLabelCount(), 0u);
  EXPECT_EQ(f.window.latestSnapshot()->frame, frozen->frame);  // nothing was re-decided
}

TEST(Annotation, AFrameSeenAMomentAgoIsLabelledWithItsOwnSimilarities) {
  AnnotatedWindow f;
  f.playAndFreeze(1.5);
  const SnapshotPtr newest = f.window.latestSnapshot();
  // Back five frames in the timeline, as a person who noticed a wrong decision would.
  f.window.showFrame(newest->frame - 5);
  const SnapshotPtr earlier = f.window.shownSnapshot();
  ASSERT_EQ(earlier->frame, newest->frame - 5);
  EXPECT_TRUE(f.panel().findChild<QLabel*>("segment_label")->text().contains(
      QStringLiteral("not re-decided")));
  std::size_t index = 0;
  while (earlier->percepts.at(index).action != anchoring::AnchoringAction::kReacquire) {
    ++index;
  }
  f.clickSegment(index);
  ASSERT_TRUE(QTest::qWaitFor([&] { return f.table().rowCount() > 0; }, kTimeoutMs));
  const CandidateList shown = f.panel().candidates();

  // "None of these: a new object", said about the earlier frame.
  QSignalSpy past(&f.controller, &ReplayController::pastFrameLabelled);
  QSignalSpy annotated(&f.controller, &ReplayController::frameAnnotated);
  f.action("new_object_action")->trigger();
  ASSERT_TRUE(past.wait(kTimeoutMs));
  EXPECT_EQ(past.at(0).at(0).toULongLong(), earlier->frame);
  EXPECT_TRUE(f.panel().message().contains(QStringLiteral("not re-decided")));
  EXPECT_EQ(annotated.count(), 0);
  EXPECT_EQ(f.window.latestSnapshot(), newest);  // the anchors since stay as they were

  const std::vector<learning::LabelRow> rows = f.storedRows();
  ASSERT_EQ(rows.size(), shown.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_DOUBLE_EQ(rows[i].frame_time_s, earlier->time_s);
    EXPECT_EQ(rows[i].similarities, shown[i].similarities);
    EXPECT_EQ(rows[i].label, 0);
  }
  // The similarities are the earlier frame's: the matcher's pair for that percept then.
  for (const anchoring::AnchoringEvent& event : earlier->events) {
    if (event.percept_id == rows[0].percept_id && event.pair &&
        event.pair->anchor_id == rows[0].anchor_id) {
      EXPECT_EQ(event.pair->similarities, rows[0].similarities);
    }
  }
  f.action("undo_decision_action")->trigger();
  ASSERT_TRUE(QTest::qWaitFor([&] { return f.storedRows().empty(); }, kTimeoutMs));
  EXPECT_EQ(f.window.latestSnapshot(), newest);
}

TEST(Annotation, TheDialogTrainsAClassifierFromTheStoresClassLabels) {
  AnnotatedWindow f;
  f.playAndFreeze(0.5);
  // Class labels as the panel stores them: red round tomatoes and white flat plates.
  const QString named = f.dir.filePath(QStringLiteral("named.sqlite"));
  {
    learning::LabelStore store = learning::LabelStore::open(named.toStdString());
    cv::RNG rng(5);
    for (int i = 0; i < 24; ++i) {
      const bool tomato = i % 2 == 0;
      classification::LabelledSegment segment;
      const int size = 18 + rng.uniform(0, 8);
      segment.bgr_patch =
          cv::Mat(tomato ? size : size / 3, tomato ? size : 2 * size, CV_8UC3,
                  tomato ? cv::Scalar(40, 40, 200 + rng.uniform(0, 40))
                         : cv::Scalar(230, 230, 230 + rng.uniform(0, 20)));
      segment.mask_patch = cv::Mat(segment.bgr_patch.size(), CV_8UC1, cv::Scalar(255));
      segment.attributes.size_m = tomato ? Eigen::Vector3d(0.07, 0.07, 0.065)
                                         : Eigen::Vector3d(0.22, 0.22, 0.02);
      segment.label = tomato ? "tomato" : "plate";
      store.addClassLabel(pipeline::classLabelOf(segment, "p0", i * 0.1, "ada", "kitchen"));
    }
  }
  TrainingDialog* dialog = f.window.showTrainingDialog();
  ASSERT_TRUE(dialog->addStore(named));
  auto* status = dialog->findChild<QLabel*>("classifier_status_label");
  auto* use = dialog->findChild<QPushButton*>("use_classifier_button");
  ASSERT_NE(status, nullptr);
  EXPECT_FALSE(use->isEnabled());
  QTest::mouseClick(dialog->findChild<QPushButton*>("train_classifier_button"), Qt::LeftButton);
  ASSERT_TRUE(QTest::qWaitFor([&] { return use->isEnabled(); }, kTimeoutMs * 3))
      << status->text().toStdString();
  EXPECT_TRUE(status->text().contains(QStringLiteral("2 labels (plate 12, tomato 12)")))
      << status->text().toStdString();
  EXPECT_TRUE(status->text().contains(QStringLiteral("held-out accuracy 1.000")))
      << status->text().toStdString();

  // This window's shell game comes classified by the simulator: the swap is refused, clearly.
  QSignalSpy failed(&f.controller, &ReplayController::annotationFailed);
  QTest::mouseClick(use, Qt::LeftButton);
  ASSERT_TRUE(failed.wait(kTimeoutMs));
  EXPECT_TRUE(failed.at(0).at(0).toString().contains(QStringLiteral("come classified")));

  // A store without class labels says so.
  const QString decisions_only = f.dir.filePath(QStringLiteral("decisions.sqlite"));
  anchorlab::test::writeStore(decisions_only, anchorlab::test::syntheticPairs(40, 3));
  TrainingDialog other;
  ASSERT_TRUE(other.addStore(decisions_only));
  auto* other_status = other.findChild<QLabel*>("classifier_status_label");
  QTest::mouseClick(other.findChild<QPushButton*>("train_classifier_button"), Qt::LeftButton);
  ASSERT_TRUE(QTest::qWaitFor(
      [&] { return other_status->text().contains(QStringLiteral("no class labels")); },
      kTimeoutMs * 3))
      << other_status->text().toStdString();
}

}  // namespace
}  // namespace anchorlab::ui
