#include <QBrush>
#include <QColor>
#include <QSignalSpy>
#include <QSortFilterProxyModel>
#include <gtest/gtest.h>

#include <anchorlab/ui/anchor_palette.hpp>
#include <anchorlab/ui/anchor_table_model.hpp>

#include "model_test_support.hpp"

namespace anchorlab::ui {
namespace {

using anchoring::AnchorState;
using Column = AnchorTableModel::Column;

pipeline::AnchorSummary anchor(const std::string& id, const std::string& class_label,
                               const std::string& color, AnchorState state,
                               Eigen::Vector3d position_m, double last_seen_s,
                               std::size_t observations) {
  pipeline::AnchorSummary a;
  a.id = id;
  a.class_label = class_label;
  a.color_word = color;
  a.state = state;
  a.position_m = position_m;
  a.last_observed_s = last_seen_s;
  a.observation_count = observations;
  return a;
}

pipeline::Snapshot threeAnchors() {
  pipeline::Snapshot s;
  s.frame = 7;
  s.frame_total = 20;
  s.time_s = 2.5;
  s.anchors = {
      anchor("cup-1", "cup", "red", AnchorState::kObserved, {0.1234, -0.5, 1.0}, 2.5, 10),
      anchor("ball-1", "ball", "green", AnchorState::kTracked, {0.3, 0.2, 0.9}, 1.25, 9),
      anchor("block-1", "block", "blue", AnchorState::kLost, {-2.0, 0.0, 3.0}, 0.5, 100),
  };
  return s;
}

QString cell(const QAbstractItemModel& m, int row, int column, int role = Qt::DisplayRole) {
  return m.data(m.index(row, column), role).toString();
}

QColor foreground(const QAbstractItemModel& m, int row, int column) {
  return m.data(m.index(row, column), Qt::ForegroundRole).value<QBrush>().color();
}

TEST(AnchorTableModel, IsEmptyBeforeTheFirstSnapshot) {
  AnchorTableModel model;
  EXPECT_EQ(model.rowCount(), 0);
  EXPECT_EQ(model.columnCount(), 9);
  EXPECT_FALSE(model.data(model.index(0, 0)).isValid());
}

TEST(AnchorTableModel, ShowsEveryAnchorOfTheSnapshot) {
  AnchorTableModel model;
  model.setSnapshot(threeAnchors());
  ASSERT_EQ(model.rowCount(), 3);
  EXPECT_EQ(cell(model, 0, Column::kId), "cup-1");
  EXPECT_EQ(cell(model, 0, Column::kClass), "cup");
  EXPECT_EQ(cell(model, 0, Column::kColor), "red");
  EXPECT_EQ(cell(model, 0, Column::kState), "observed");
  EXPECT_EQ(cell(model, 1, Column::kState), "tracked");
  EXPECT_EQ(cell(model, 2, Column::kState), "lost");
  EXPECT_EQ(cell(model, 1, Column::kLastSeen), "1.250");
  EXPECT_EQ(cell(model, 0, Column::kPosition), "(0.123, -0.500, 1.000)");
  EXPECT_EQ(cell(model, 2, Column::kObservations), "100");
  EXPECT_EQ(model.anchorAt(1).id, "ball-1");
}

TEST(AnchorTableModel, ShowsNoNegativeZero) {
  pipeline::Snapshot s;
  s.anchors = {
      anchor("cup-1", "cup", "red", AnchorState::kObserved, {-0.0001, -0.0, 0.0004}, 0.0, 1)};
  AnchorTableModel model;
  model.setSnapshot(s);
  EXPECT_EQ(cell(model, 0, Column::kPosition), "(0.000, 0.000, 0.000)");
}

TEST(AnchorTableModel, NamesItsColumns) {
  AnchorTableModel model;
  EXPECT_EQ(test::columnHeaders(model),
            QStringList({"id", "class", "colour", "state", "last seen (s)", "position (m)",
                         "observations", "particles", "believed relations"}));
}

TEST(AnchorTableModel, ShowsATrackedAnchorsParticlesAndRelations) {
  pipeline::Snapshot s = threeAnchors();
  anchoring::TrackBelief belief;
  belief.particle_count = 300;
  belief.relations = {{"under", "ball-1", "cup-1", 0.91},
                      {"occluded_by", "ball-1", "cup-1", 0.91},
                      {"under", "ball-1", "cup-2", 0.02}};
  s.anchors[1].belief = belief;
  s.anchors[0].belief = belief;  // observed: a stale belief is not shown
  AnchorTableModel model;
  model.setSnapshot(s);
  EXPECT_EQ(cell(model, 1, Column::kParticles), "300");
  EXPECT_EQ(cell(model, 1, Column::kRelation),
            "ball-1 under cup-1 0.91; ball-1 occluded_by cup-1 0.91");
  EXPECT_EQ(cell(model, 0, Column::kParticles), "");
  EXPECT_EQ(cell(model, 0, Column::kRelation), "");
  EXPECT_EQ(cell(model, 2, Column::kRelation), "");
  // The id cell carries the swatch every view draws the anchor in.
  EXPECT_EQ(model.data(model.index(1, Column::kId), Qt::DecorationRole).value<QColor>(),
            anchorColor("ball-1"));
}

TEST(AnchorTableModel, ColoursTheStateColumnOnly) {
  AnchorTableModel model;
  model.setSnapshot(threeAnchors());
  const QColor observed = foreground(model, 0, Column::kState);
  const QColor tracked = foreground(model, 1, Column::kState);
  const QColor lost = foreground(model, 2, Column::kState);
  EXPECT_GT(observed.green(), observed.red());
  EXPECT_GT(observed.green(), observed.blue());
  EXPECT_GT(tracked.red(), tracked.green());
  EXPECT_GT(tracked.green(), tracked.blue());
  EXPECT_EQ(lost.red(), lost.green());
  EXPECT_EQ(lost.green(), lost.blue());
  EXPECT_FALSE(model.data(model.index(0, Column::kId), Qt::ForegroundRole).isValid());
}

TEST(AnchorTableModel, SortsNumericColumnsAsNumbersThroughAProxy) {
  AnchorTableModel model;
  model.setSnapshot(threeAnchors());
  QSortFilterProxyModel proxy;
  proxy.setSourceModel(&model);
  proxy.setSortRole(Qt::UserRole);

  // As text "10" < "100" < "9"; as numbers 9 < 10 < 100.
  proxy.sort(Column::kObservations, Qt::AscendingOrder);
  EXPECT_EQ(cell(proxy, 0, Column::kId), "ball-1");
  EXPECT_EQ(cell(proxy, 1, Column::kId), "cup-1");
  EXPECT_EQ(cell(proxy, 2, Column::kId), "block-1");

  proxy.sort(Column::kLastSeen, Qt::DescendingOrder);
  EXPECT_EQ(cell(proxy, 0, Column::kId), "cup-1");

  // Certainty order, not alphabetical ("lost" < "observed" < "tracked").
  proxy.sort(Column::kState, Qt::AscendingOrder);
  EXPECT_EQ(cell(proxy, 0, Column::kState), "observed");
  EXPECT_EQ(cell(proxy, 1, Column::kState), "tracked");
  EXPECT_EQ(cell(proxy, 2, Column::kState), "lost");

  // Distance from the origin: block-1 is farthest.
  proxy.sort(Column::kPosition, Qt::DescendingOrder);
  EXPECT_EQ(cell(proxy, 0, Column::kId), "block-1");

  const QVariant observations = model.data(model.index(0, Column::kObservations), Qt::UserRole);
  EXPECT_NE(observations.userType(), QMetaType::QString);
  EXPECT_EQ(observations.toInt(), 10);
}

TEST(AnchorTableModel, GrowsInPlaceWhenAnchorsAreOnlyAdded) {
  AnchorTableModel model;
  model.setSnapshot(threeAnchors());
  QSignalSpy reset(&model, &QAbstractItemModel::modelReset);
  QSignalSpy inserted(&model, &QAbstractItemModel::rowsInserted);
  QSignalSpy changed(&model, &QAbstractItemModel::dataChanged);

  pipeline::Snapshot next = threeAnchors();
  next.anchors[0].state = AnchorState::kTracked;
  next.anchors.push_back(
      anchor("apple-1", "apple", "red", AnchorState::kObserved, {0, 0, 1}, 3.0, 1));
  model.setSnapshot(next);

  EXPECT_EQ(reset.count(), 0);
  ASSERT_EQ(inserted.count(), 1);
  EXPECT_EQ(inserted.at(0).at(1).toInt(), 3);
  EXPECT_EQ(inserted.at(0).at(2).toInt(), 3);
  EXPECT_EQ(changed.count(), 1);
  ASSERT_EQ(model.rowCount(), 4);
  EXPECT_EQ(cell(model, 0, Column::kState), "tracked");
  EXPECT_EQ(cell(model, 3, Column::kId), "apple-1");
}

TEST(AnchorTableModel, ResetsWhenTheAnchorsAreDifferent) {
  AnchorTableModel model;
  model.setSnapshot(threeAnchors());
  QSignalSpy reset(&model, &QAbstractItemModel::modelReset);

  pipeline::Snapshot restarted;
  restarted.anchors = {
      anchor("ball-1", "ball", "green", AnchorState::kObserved, Eigen::Vector3d::Zero(), 0.0, 1)};
  model.setSnapshot(restarted);
  EXPECT_EQ(reset.count(), 1);
  ASSERT_EQ(model.rowCount(), 1);
  EXPECT_EQ(cell(model, 0, Column::kId), "ball-1");

  model.clear();
  EXPECT_EQ(model.rowCount(), 0);
}

TEST(AnchorTableModel, AMergedAnchorSaysWhoseSegmentItIsIn) {
  AnchorTableModel model;
  pipeline::Snapshot s = threeAnchors();
  s.anchors[2].merged_with = "cup-1";
  model.setSnapshot(s);
  EXPECT_EQ(cell(model, 2, Column::kRelation), "merged with cup-1");
  EXPECT_EQ(cell(model, 0, Column::kRelation), "");
}

}  // namespace
}  // namespace anchorlab::ui
