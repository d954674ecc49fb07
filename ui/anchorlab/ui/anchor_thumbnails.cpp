#include <algorithm>

#include <anchorlab/ui/anchor_thumbnails.hpp>

namespace anchorlab::ui {

void AnchorThumbnails::add(const pipeline::Snapshot& snapshot) {
  if (!snapshot.view || snapshot.view->bgr.empty() || snapshot.view->bgr.type() != CV_8UC3) {
    return;
  }
  const cv::Mat& bgr = snapshot.view->bgr;
  const cv::Rect frame(0, 0, bgr.cols, bgr.rows);
  for (const pipeline::PerceptOutcome& outcome : snapshot.percepts) {
    for (const pipeline::PerceptOutline& outline : snapshot.view->outlines) {
      if (outline.percept_id != outcome.percept_id || outline.box.area() == 0) {
        continue;
      }
      // A square around the segment, with a margin, so thumbnails of tall and flat objects
      // compare at one scale.
      const int side = std::max(outline.box.width, outline.box.height) * 5 / 4 + 4;
      const cv::Point centre = (outline.box.tl() + outline.box.br()) / 2;
      const cv::Rect square =
          cv::Rect(centre.x - side / 2, centre.y - side / 2, side, side) & frame;
      if (square.area() == 0) {
        continue;
      }
      const cv::Mat crop = bgr(square);
      const QImage image(crop.data, crop.cols, crop.rows, static_cast<int>(crop.step),
                         QImage::Format_BGR888);
      // copy(): a crop already of thumbnail size would otherwise share the frame's buffer.
      images_.insert(
          QString::fromStdString(outcome.anchor_id),
          image.scaled(kSize, kSize, Qt::KeepAspectRatio, Qt::SmoothTransformation).copy());
    }
  }
}

}  // namespace anchorlab::ui
