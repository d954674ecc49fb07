#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <QWidget>

#include <anchorlab/anchoring/anchoring_event.hpp>

namespace anchorlab::ui {

/// A horizontal strip across the run: one lane of markers per anchoring action (acquire,
/// re-acquire, track), the head (newest processed frame), a cursor at the frame the views show,
/// and the frames no longer kept greyed. A click asks for a frame: the nearest marker within
/// 5 px, else the frame under the mouse, always inside the kept range. Painting buckets markers
/// per pixel column, so thousands of events cost no more than the strip's width.
class TimelineWidget : public QWidget {
  Q_OBJECT

 public:
  explicit TimelineWidget(QWidget* parent = nullptr);

  /// Frames in the run; 0 when unknown (a live source): the axis then ends at the head.
  void setFrameCount(std::size_t frames);
  /// Adds markers for `events` (any order; frames as in AnchoringEvent::frame).
  void addEvents(const std::vector<anchoring::AnchoringEvent>& events);
  /// Forgets every marker and frame (a restart).
  void clear();
  /// The newest processed frame.
  void setHeadFrame(std::size_t frame);
  /// The frame the views show (may be behind the head).
  void setCurrentFrame(std::size_t frame);
  /// The frames kept in the history, inclusive; the only ones a click can ask for. Until set,
  /// every frame up to the head.
  void setAvailableFrames(std::size_t first, std::size_t last);

  /// The frames with at least one event, ascending, each once.
  std::vector<std::size_t> markerFrames() const;
  /// The frame drawn at widget column `x`, clamped to the axis.
  std::size_t frameAt(int x) const;
  /// The widget column frame `frame` is drawn at.
  int xForFrame(std::size_t frame) const;

  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 signals:
  /// The user clicked (or dragged to) `frame`, inside the available range.
  void frameRequested(std::size_t frame);
  /// The user clicked `frame` beyond the newest processed one (the run's frame count known):
  /// a seek ahead, which the window plays up to.
  void aheadRequested(std::size_t frame);

 protected:
  bool event(QEvent* event) override;
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;

 private:
  struct Marker {
    std::size_t frame = 0;
    double time_s = 0.0;
    anchoring::AnchoringAction action = anchoring::AnchoringAction::kAcquire;
    std::string anchor_id;
    /// The decision's score where there was one (acquire, re-acquire).
    std::optional<double> score;
  };

  /// Frames the axis spans (at least 1).
  std::size_t axisFrames() const;
  /// The widget columns of the axis: the lane labels sit left of `left`.
  int axisLeft() const;
  /// Measures the lane labels again (the font changed); xForFrame runs per event, so the width
  /// is kept, not measured per call.
  void updateAxisLeft();
  int axisRight() const;
  /// The first and last frame a click may ask for.
  std::pair<std::size_t, std::size_t> choosableFrames() const;
  /// The frame of the marker nearest `x` within 5 px, markers in [first, last] only.
  std::optional<std::size_t> markerNear(int x, std::size_t first, std::size_t last) const;
  /// frameRequested for a click or drag at `x`, unless it asks for the same frame again.
  void requestFrameAt(int x);
  QString toolTipFor(std::size_t frame) const;

  /// Sorted by frame.
  std::vector<Marker> markers_;
  int axis_left_ = 0;
  std::size_t frame_count_ = 0;
  std::size_t head_ = 0;
  std::size_t current_ = 0;
  std::optional<std::pair<std::size_t, std::size_t>> available_;
  std::optional<std::size_t> last_requested_;
};

}  // namespace anchorlab::ui
