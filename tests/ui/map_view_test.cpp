#include <memory>

#include <QApplication>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QTest>
#include <QWheelEvent>
#include <gtest/gtest.h>

#include <anchorlab/ui/anchor_palette.hpp>
#include <anchorlab/ui/map_view.hpp>

#include "pixel_test_support.hpp"
#include "shell_game_support.hpp"

namespace anchorlab::ui {
namespace {

using anchoring::AnchorState;
using test::blockUnderCup;
using test::colourAt;
using test::rendered;
using test::similarColour;

pipeline::AnchorSummary anchor(const std::string& id, AnchorState state, Eigen::Vector3d position) {
  pipeline::AnchorSummary a;
  a.id = id;
  a.state = state;
  a.position_m = position;
  a.size_m = {0.08, 0.08, 0.10};
  return a;
}

anchoring::RelationBelief relation(const std::string& name, const std::string& object,
                                   double probability) {
  return {name, "block-1", object, probability};
}

/// No table: an observed cup, a tracked block with two particles and five relations, a lost
/// ball.
std::shared_ptr<pipeline::Snapshot> handMade() {
  auto snapshot = std::make_shared<pipeline::Snapshot>();
  snapshot->anchors.push_back(anchor("cup-1", AnchorState::kObserved, {0.0, 0.0, 0.05}));
  pipeline::AnchorSummary block = anchor("block-1", AnchorState::kTracked, {0.3, 0.0, 0.02});
  block.size_m = {0.04, 0.04, 0.04};
  anchoring::TrackBelief belief;
  belief.mean_m = block.position_m;
  belief.particles = {{{0.3, 0.1, 0.02}, 0.8}, {{0.3, -0.1, 0.02}, 0.2}};
  belief.relations = {relation("near", "cup-1", 0.10), relation("under", "cup-1", 0.40),
                      relation("far", "cup-1", 0.04), relation("occluded_by", "cup-1", 0.30),
                      relation("left_of", "cup-1", 0.1001)};
  block.belief = belief;
  snapshot->anchors.push_back(block);
  snapshot->anchors.push_back(anchor("ball-1", AnchorState::kLost, {-0.3, 0.0, 0.03}));
  return snapshot;
}

/// QTest::mouseMove carries no button state to a widget in Qt 5: a drag is sent by hand.
void moveWithButtonDown(QWidget& widget, const QPointF& pos) {
  QMouseEvent move(QEvent::MouseMove, pos, widget.mapToGlobal(pos.toPoint()), Qt::NoButton,
                   Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(&widget, &move);
}

/// For readable failures: GoogleTest prints a QStringList byte by byte.
std::string joined(const QStringList& texts) {
  return texts.join(" | ").toStdString();
}

QPointF at(const MapView& map, const Eigen::Vector3d& position) {
  return map.worldToWidget(position.head<2>());
}

TEST(MapView, ListsTheBlockUnderItsCup) {
  const test::BlockUnderCup& moment = blockUnderCup();
  MapView map;
  map.resize(560, 460);
  map.showSnapshot(moment.snapshot, moment.trails);
  const QString expected =
      QStringLiteral("%1 under %2 %3")
          .arg(QString::fromStdString(moment.block_id), QString::fromStdString(moment.cup_id))
          .arg(moment.probability, 0, 'f', 2);
  EXPECT_TRUE(map.relationTexts().contains(expected))
      << map.relationTexts().join("; ").toStdString();
  for (const QString& text : map.relationTexts()) {
    EXPECT_TRUE(QRegularExpression(QStringLiteral("^block-\\d+ \\w+ cup-\\d+ [01]\\.\\d\\d$"))
                    .match(text)
                    .hasMatch())
        << text.toStdString();
  }
  // The table fits the view: its corners inside, and it fills most of one direction.
  const auto& table = moment.snapshot->view->table_xy;
  ASSERT_FALSE(table.empty());
  QRectF drawn;
  for (const Eigen::Vector2d& corner : table) {
    const QPointF p = map.worldToWidget(corner);
    EXPECT_TRUE(QRectF(map.rect()).contains(p));
    drawn = drawn.isNull() ? QRectF(p, QSizeF(1, 1)) : drawn.united(QRectF(p, QSizeF(1, 1)));
  }
  EXPECT_TRUE(drawn.width() > 0.7 * map.width() || drawn.height() > 0.7 * map.height());
  // x right, y away from the camera: up the screen.
  EXPECT_LT(map.worldToWidget({0.0, 0.0}).x(), map.worldToWidget({0.1, 0.0}).x());
  EXPECT_GT(map.worldToWidget({0.0, 0.0}).y(), map.worldToWidget({0.0, 0.1}).y());
}

TEST(MapView, ShowsTheMostProbableRelationsAndTiesWithTheLast) {
  MapView map;
  map.resize(500, 400);
  map.showSnapshot(handMade(), AnchorTrails());
  // 0.04 is under 5 %; left_of (0.1001) and near (0.10) both show 0.10, the third place: both
  // are kept.
  EXPECT_EQ(joined(map.relationTexts()),
            "block-1 under cup-1 0.40 | block-1 occluded_by cup-1 0.30 | "
            "block-1 left_of cup-1 0.10 | block-1 near cup-1 0.10");

  auto fewer = handMade();
  fewer->anchors[1].belief->relations.push_back(relation("behind", "cup-1", 0.2));
  map.showSnapshot(fewer, AnchorTrails());
  EXPECT_EQ(joined(map.relationTexts()),
            "block-1 under cup-1 0.40 | block-1 occluded_by cup-1 0.30 | "
            "block-1 behind cup-1 0.20");
  map.showSnapshot(nullptr, AnchorTrails());
  EXPECT_TRUE(map.relationTexts().isEmpty());
  EXPECT_FALSE(rendered(map).isNull());
}

TEST(MapView, DrawsParticlesLostAnchorsAndTheHighlight) {
  const auto snapshot = handMade();
  MapView map;
  map.resize(500, 400);
  map.showSnapshot(snapshot, AnchorTrails());
  // Without a table the anchors are fitted.
  for (const pipeline::AnchorSummary& a : snapshot->anchors) {
    EXPECT_TRUE(QRectF(map.rect()).contains(at(map, a.position_m))) << a.id;
  }
  const QColor block = anchorColor("block-1");
  const Eigen::Vector3d heavy = snapshot->anchors[1].belief->particles[0].position_m;
  const Eigen::Vector3d light = snapshot->anchors[1].belief->particles[1].position_m;
  const QImage with_particles = rendered(map);
  const QColor heavy_pixel = colourAt(with_particles, at(map, heavy));
  const QColor light_pixel = colourAt(with_particles, at(map, light));
  EXPECT_TRUE(similarColour(heavy_pixel, block, 60)) << heavy_pixel.name().toStdString();
  // Alpha by weight: the light particle is paler, nearer the background.
  EXPECT_GT(light_pixel.lightness(), heavy_pixel.lightness());
  map.setShowParticles(false);
  EXPECT_FALSE(similarColour(colourAt(rendered(map), at(map, heavy)), block, 60));

  const QColor lost_centre = colourAt(with_particles, at(map, snapshot->anchors[2].position_m));
  EXPECT_TRUE(similarColour(lost_centre, QColor(150, 150, 150), 60))
      << lost_centre.name().toStdString();

  const QPointF cup = at(map, snapshot->anchors[0].position_m);
  const QColor border = anchorColor("cup-1").darker(140);
  const int plain = test::pixelsLike(rendered(map), cup, 40, border, 30);
  map.setHighlightedAnchor("cup-1");
  const int highlighted = test::pixelsLike(rendered(map), cup, 40, border, 30);
  EXPECT_GT(highlighted, 2 * plain) << plain << " → " << highlighted;
}

TEST(MapView, AClickNamesTheAnchorUnderItAndADragPans) {
  const auto snapshot = handMade();
  MapView map;
  map.resize(500, 400);
  map.show();
  map.showSnapshot(snapshot, AnchorTrails());
  QSignalSpy clicked(&map, &MapView::anchorClicked);
  for (const pipeline::AnchorSummary& a : snapshot->anchors) {
    QTest::mouseClick(&map, Qt::LeftButton, {}, at(map, a.position_m).toPoint());
    ASSERT_EQ(clicked.count(), 1) << a.id;
    EXPECT_EQ(clicked.takeFirst().at(0).toString().toStdString(), a.id);
  }
  const QPoint empty = at(map, {0.15, 0.15, 0.0}).toPoint();
  EXPECT_TRUE(map.anchorAt(empty).isEmpty());

  // A drag moves the map with the mouse and is not a click.
  const QPointF before = at(map, snapshot->anchors[0].position_m);
  QTest::mousePress(&map, Qt::LeftButton, {}, before.toPoint());
  moveWithButtonDown(map, before + QPointF(15, 5));
  moveWithButtonDown(map, before + QPointF(30, 10));
  QTest::mouseRelease(&map, Qt::LeftButton, {}, before.toPoint() + QPoint(30, 10));
  EXPECT_EQ(clicked.count(), 0);
  const QPointF after = at(map, snapshot->anchors[0].position_m);
  EXPECT_NEAR(after.x() - before.x(), 30.0, 1.0);
  EXPECT_NEAR(after.y() - before.y(), 10.0, 1.0);
}

TEST(MapView, TheWheelZoomsAboutTheCursorAndRFitsAgain) {
  const auto snapshot = handMade();
  MapView map;
  map.resize(500, 400);
  map.show();
  map.showSnapshot(snapshot, AnchorTrails());
  const QPointF fitted_cup = at(map, snapshot->anchors[0].position_m);
  const QPointF cursor = at(map, snapshot->anchors[1].position_m);
  const double fitted_width = at(map, {0.1, 0, 0}).x() - at(map, {0, 0, 0}).x();

  QWheelEvent wheel(cursor, QPointF(map.mapToGlobal(cursor.toPoint())), QPoint(), QPoint(0, 240),
                    Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(&map, &wheel);
  EXPECT_GT(at(map, {0.1, 0, 0}).x() - at(map, {0, 0, 0}).x(), 1.3 * fitted_width);
  const QPointF still = at(map, snapshot->anchors[1].position_m);
  EXPECT_NEAR(still.x(), cursor.x(), 0.5);
  EXPECT_NEAR(still.y(), cursor.y(), 0.5);
  // A zoomed view stays as the user left it when the next frame comes.
  map.showSnapshot(snapshot, AnchorTrails());
  EXPECT_NEAR(at(map, snapshot->anchors[1].position_m).x(), cursor.x(), 0.5);

  QTest::keyClick(&map, Qt::Key_R);
  EXPECT_NEAR(at(map, snapshot->anchors[0].position_m).x(), fitted_cup.x(), 0.5);
  EXPECT_NEAR(at(map, snapshot->anchors[0].position_m).y(), fitted_cup.y(), 0.5);
}

}  // namespace
}  // namespace anchorlab::ui
