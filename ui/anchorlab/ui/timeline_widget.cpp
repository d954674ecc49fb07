#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <QHelpEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QToolTip>

#include <anchorlab/ui/timeline_widget.hpp>

namespace anchorlab::ui {
namespace {

using anchoring::AnchoringAction;

constexpr std::array<AnchoringAction, 3> kLanes = {
    AnchoringAction::kAcquire, AnchoringAction::kReacquire, AnchoringAction::kTrack};
constexpr int kTop = 7;  // room for the head's triangle
constexpr int kLaneHeight = 10;
constexpr int kLaneGap = 3;
constexpr int kLanesBottom = kTop + 3 * kLaneHeight + 2 * kLaneGap;
constexpr int kAxisTextHeight = 16;
constexpr int kRightMargin = 10;
/// A click this close to a marker selects the marker's frame.
constexpr int kSnapPx = 5;
/// Events listed in one tooltip; a frame with more says how many more.
constexpr int kMaxToolTipLines = 8;

QColor actionColour(AnchoringAction action) {
  switch (action) {
    case AnchoringAction::kAcquire:
      return {46, 160, 67};
    case AnchoringAction::kReacquire:
      return {31, 111, 235};
    case AnchoringAction::kTrack:
      return {230, 126, 0};
  }
  return Qt::gray;
}

int laneTop(std::size_t lane) {
  return kTop + static_cast<int>(lane) * (kLaneHeight + kLaneGap);
}

QFont smallFont(const QFont& base) {
  QFont font = base;
  font.setPointSizeF(std::max(7.0, base.pointSizeF() * 0.85));
  return font;
}

/// A "round" frame step (1, 2 or 5 × 10ⁿ) whose ticks lie at least `min_px` apart.
std::size_t tickStep(double px_per_frame, double min_px) {
  for (std::size_t magnitude = 1;; magnitude *= 10) {
    for (const std::size_t factor : {1, 2, 5}) {
      if (static_cast<double>(magnitude * factor) * px_per_frame >= min_px ||
          magnitude > 100000000) {
        return magnitude * factor;
      }
    }
  }
}

}  // namespace

TimelineWidget::TimelineWidget(QWidget* parent) : QWidget(parent) {
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
  updateAxisLeft();
}

QSize TimelineWidget::sizeHint() const {
  return {600, kLanesBottom + kAxisTextHeight + 4};
}

QSize TimelineWidget::minimumSizeHint() const {
  return {axisLeft() + 80, kLanesBottom + kAxisTextHeight + 4};
}

void TimelineWidget::setFrameCount(std::size_t frames) {
  frame_count_ = frames;
  update();
}

void TimelineWidget::addEvents(const std::vector<anchoring::AnchoringEvent>& events) {
  const auto old_end = static_cast<std::ptrdiff_t>(markers_.size());
  for (const anchoring::AnchoringEvent& event : events) {
    Marker marker;
    marker.frame = event.frame;
    marker.time_s = event.time_s;
    marker.action = event.action;
    marker.anchor_id = event.anchor_id;
    if (event.pair) {
      marker.score = event.pair->score;
    }
    markers_.push_back(std::move(marker));
  }
  // Events come in frame order almost always: merging is linear then.
  const auto by_frame = [](const Marker& a, const Marker& b) { return a.frame < b.frame; };
  std::stable_sort(markers_.begin() + old_end, markers_.end(), by_frame);
  std::inplace_merge(markers_.begin(), markers_.begin() + old_end, markers_.end(), by_frame);
  update();
}

void TimelineWidget::clear() {
  markers_.clear();
  head_ = current_ = 0;
  available_.reset();
  last_requested_.reset();
  update();
}

void TimelineWidget::setHeadFrame(std::size_t frame) {
  head_ = frame;
  update();
}

void TimelineWidget::setCurrentFrame(std::size_t frame) {
  current_ = frame;
  update();
}

void TimelineWidget::setAvailableFrames(std::size_t first, std::size_t last) {
  available_ = std::make_pair(std::min(first, last), std::max(first, last));
  update();
}

std::vector<std::size_t> TimelineWidget::markerFrames() const {
  std::vector<std::size_t> frames;
  for (const Marker& marker : markers_) {
    if (frames.empty() || frames.back() != marker.frame) {
      frames.push_back(marker.frame);
    }
  }
  return frames;
}

std::size_t TimelineWidget::axisFrames() const {
  if (frame_count_ > 0) {
    return frame_count_;
  }
  const std::size_t last_marker = markers_.empty() ? 0 : markers_.back().frame;
  return std::max(head_, last_marker) + 1;
}

int TimelineWidget::axisLeft() const {
  return axis_left_;
}

void TimelineWidget::updateAxisLeft() {
  axis_left_ = QFontMetrics(smallFont(font())).horizontalAdvance(QStringLiteral("re-acquire")) + 14;
}

int TimelineWidget::axisRight() const {
  return std::max(axisLeft() + 1, width() - kRightMargin);
}

int TimelineWidget::xForFrame(std::size_t frame) const {
  const std::size_t frames = axisFrames();
  if (frames <= 1) {
    return axisLeft();
  }
  const double fraction = static_cast<double>(std::min(frame, frames - 1)) / (frames - 1);
  return axisLeft() + static_cast<int>(std::lround(fraction * (axisRight() - axisLeft())));
}

std::size_t TimelineWidget::frameAt(int x) const {
  const std::size_t frames = axisFrames();
  const double fraction =
      std::clamp(static_cast<double>(x - axisLeft()) / (axisRight() - axisLeft()), 0.0, 1.0);
  return static_cast<std::size_t>(std::lround(fraction * static_cast<double>(frames - 1)));
}

std::pair<std::size_t, std::size_t> TimelineWidget::choosableFrames() const {
  return available_ ? *available_ : std::make_pair(std::size_t{0}, head_);
}

std::optional<std::size_t> TimelineWidget::markerNear(int x, std::size_t first,
                                                      std::size_t last) const {
  // Frames map to columns monotonically: the nearest marker is next to the frame under x.
  const auto by_frame = [](const Marker& m, std::size_t frame) { return m.frame < frame; };
  const auto begin = std::lower_bound(markers_.begin(), markers_.end(), first, by_frame);
  const auto end = std::lower_bound(begin, markers_.end(), last + 1, by_frame);
  const auto after = std::lower_bound(begin, end, frameAt(x), by_frame);
  std::optional<std::size_t> nearest;
  int nearest_px = kSnapPx + 1;
  for (const auto it : {after, after == begin ? end : std::prev(after)}) {
    if (it != end && std::abs(xForFrame(it->frame) - x) < nearest_px) {
      nearest = it->frame;
      nearest_px = std::abs(xForFrame(it->frame) - x);
    }
  }
  return nearest;
}

void TimelineWidget::requestFrameAt(int x) {
  const auto [first, last] = choosableFrames();
  const std::size_t frame =
      markerNear(x, first, last).value_or(std::clamp(frameAt(x), first, last));
  if (last_requested_ != frame) {
    last_requested_ = frame;
    emit frameRequested(frame);
  }
}

void TimelineWidget::mousePressEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton) {
    last_requested_.reset();
    const std::size_t frame = frameAt(event->pos().x());
    if (frame_count_ > 0 && frame > head_) {
      // Not processed yet: anchoring is sequential, so the window plays there.
      emit aheadRequested(frame);
    } else {
      requestFrameAt(event->pos().x());
    }
  }
  QWidget::mousePressEvent(event);
}

void TimelineWidget::mouseMoveEvent(QMouseEvent* event) {
  if ((event->buttons() & Qt::LeftButton) != 0) {
    requestFrameAt(event->pos().x());
  }
  QWidget::mouseMoveEvent(event);
}

QString TimelineWidget::toolTipFor(std::size_t frame) const {
  QStringList lines;
  int more = 0;
  for (const Marker& marker : markers_) {
    if (marker.frame != frame) {
      continue;
    }
    if (lines.size() >= kMaxToolTipLines) {
      ++more;
      continue;
    }
    QString line = QStringLiteral("%1 s %2 %3")
                       .arg(marker.time_s, 0, 'f', 1)
                       .arg(QString::fromLatin1(anchoring::anchoringActionName(marker.action)),
                            QString::fromStdString(marker.anchor_id));
    if (marker.score) {
      line += QStringLiteral(" (score %1)").arg(*marker.score, 0, 'f', 2);
    }
    lines << line;
  }
  if (more > 0) {
    lines << tr("… and %1 more").arg(more);
  }
  return tr("Frame %1").arg(frame) + QLatin1Char('\n') + lines.join(QLatin1Char('\n'));
}

bool TimelineWidget::event(QEvent* event) {
  if (event->type() == QEvent::FontChange) {
    updateAxisLeft();
  }
  if (event->type() == QEvent::ToolTip) {
    const auto* help = static_cast<QHelpEvent*>(event);
    const std::optional<std::size_t> frame =
        markerNear(help->pos().x(), 0, std::numeric_limits<std::size_t>::max() - 1);
    if (frame) {
      QToolTip::showText(help->globalPos(), toolTipFor(*frame), this);
    } else {
      QToolTip::hideText();
      event->ignore();
    }
    return true;
  }
  return QWidget::event(event);
}

void TimelineWidget::paintEvent(QPaintEvent* /*event*/) {
  QPainter painter(this);
  const int left = axisLeft();
  const int right = axisRight();
  painter.setFont(smallFont(font()));
  const QFontMetrics metrics(painter.font());

  for (std::size_t lane = 0; lane < kLanes.size(); ++lane) {
    const QRect strip(left, laneTop(lane), right - left + 1, kLaneHeight);
    painter.fillRect(strip, palette().base());
    painter.setPen(actionColour(kLanes[lane]).darker(115));
    painter.drawText(QRect(2, strip.top() - 3, left - 8, kLaneHeight + 6),
                     Qt::AlignRight | Qt::AlignVCenter,
                     QString::fromLatin1(anchoring::anchoringActionName(kLanes[lane])));
  }

  // One bar per pixel column and lane, however many events fall in it.
  std::array<std::vector<bool>, 3> columns;
  for (auto& lane : columns) {
    lane.assign(static_cast<std::size_t>(right - left + 1), false);
  }
  for (const Marker& marker : markers_) {
    const auto lane = static_cast<std::size_t>(marker.action);
    columns[lane][static_cast<std::size_t>(xForFrame(marker.frame) - left)] = true;
  }
  for (std::size_t lane = 0; lane < kLanes.size(); ++lane) {
    const QColor colour = actionColour(kLanes[lane]);
    for (std::size_t column = 0; column < columns[lane].size(); ++column) {
      if (columns[lane][column]) {
        painter.fillRect(QRect(left + static_cast<int>(column), laneTop(lane), 2, kLaneHeight),
                         colour);
      }
    }
  }

  // Frames that cannot be chosen (dropped from the history, not yet processed): greyed.
  const auto [first, last] = choosableFrames();
  const QColor grey(128, 128, 128, 110);
  if (first > 0) {
    painter.fillRect(QRect(left, kTop, xForFrame(first) - left, kLanesBottom - kTop), grey);
  }
  if (last + 1 < axisFrames()) {
    painter.fillRect(QRect(xForFrame(last) + 1, kTop, right - xForFrame(last), kLanesBottom - kTop),
                     grey);
  }

  // Frame numbers under the lanes.
  const double px_per_frame = static_cast<double>(right - left) /
                              static_cast<double>(std::max<std::size_t>(1, axisFrames() - 1));
  const std::size_t step =
      tickStep(px_per_frame, metrics.horizontalAdvance(QStringLiteral("00000")) + 16);
  painter.setPen(palette().color(QPalette::WindowText));
  for (std::size_t frame = 0; frame < axisFrames(); frame += step) {
    const int x = xForFrame(frame);
    painter.drawLine(x, kLanesBottom, x, kLanesBottom + 3);
    const QString text = QString::number(frame);
    const int w = metrics.horizontalAdvance(text);
    painter.drawText(std::min(x - w / 2, width() - w - 1), kLanesBottom + 3 + metrics.ascent(),
                     text);
  }

  painter.setRenderHint(QPainter::Antialiasing);
  // The head: a dark triangle above the lanes.
  const double head_x = xForFrame(head_) + 0.5;
  painter.setPen(Qt::NoPen);
  painter.setBrush(QColor(60, 60, 60));
  painter.drawPolygon(
      QPolygonF({QPointF(head_x - 4, 0), QPointF(head_x + 4, 0), QPointF(head_x, kTop - 1)}));
  // The cursor: across the lanes, in the highlight colour.
  const double cursor_x = xForFrame(current_) + 0.5;
  painter.setPen(QPen(palette().color(QPalette::Highlight), 2.0));
  painter.drawLine(QPointF(cursor_x, kTop - 2), QPointF(cursor_x, kLanesBottom + 1));
}

}  // namespace anchorlab::ui
