#include <climits>
#include <cstdio>

#include <opencv2/imgproc.hpp>

#include <anchorlab/classification/segment_directory.hpp>
#include <anchorlab/pipeline/class_labels.hpp>

namespace anchorlab::pipeline {

std::optional<classification::LabelledSegment> segmentOfPercept(const Snapshot& snapshot,
                                                                const std::string& percept_id,
                                                                const std::string& label) {
  if (!snapshot.view || snapshot.view->bgr.empty()) {
    return std::nullopt;
  }
  const FrameView& view = *snapshot.view;
  for (std::size_t i = 0; i < snapshot.percepts.size() && i < view.outlines.size(); ++i) {
    const PerceptOutline& outline = view.outlines[i];
    if (snapshot.percepts[i].percept_id != percept_id) {
      continue;
    }
    const cv::Rect box = outline.box & cv::Rect(0, 0, view.bgr.cols, view.bgr.rows);
    if (box.area() == 0) {
      return std::nullopt;
    }
    classification::LabelledSegment segment;
    segment.bgr_patch = view.bgr(box).clone();
    if (!outline.mask.empty() && outline.mask.size() == outline.box.size() &&
        box == outline.box) {
      segment.mask_patch = outline.mask.clone();
    } else {
      // A view without masks (from another process): the outer contours, filled.
      segment.mask_patch = cv::Mat::zeros(box.size(), CV_8UC1);
      cv::drawContours(segment.mask_patch, outline.contours, -1, cv::Scalar(255), cv::FILLED,
                       cv::LINE_8, cv::noArray(), INT_MAX, -box.tl());
    }
    if (cv::countNonZero(segment.mask_patch) == 0) {
      return std::nullopt;
    }
    segment.attributes.id = percept_id;
    segment.attributes.time_s = snapshot.time_s;
    segment.attributes.size_m = snapshot.percepts[i].size_m;
    segment.label = label;
    char where[96];
    std::snprintf(where, sizeof where, "frame %zu %s", snapshot.frame + 1, percept_id.c_str());
    segment.source = where;
    return segment;
  }
  return std::nullopt;
}

learning::ClassLabel classLabelOf(const classification::LabelledSegment& segment,
                                  const std::string& percept_id, double frame_time_s,
                                  const std::string& annotator, const std::string& session) {
  learning::ClassLabel label;
  label.annotator = annotator;
  label.session = session;
  label.frame_time_s = frame_time_s;
  label.percept_id = percept_id;
  label.label = segment.label;
  const Eigen::Vector3d& size = segment.attributes.size_m;
  label.size_m = {size.x(), size.y(), size.z()};
  label.patch_png = classification::encodeSegmentImage(segment);
  return label;
}

std::vector<classification::LabelledSegment> segmentsOfStore(const learning::LabelStore& store) {
  std::vector<classification::LabelledSegment> segments;
  for (const learning::ClassLabel& label : store.classLabels()) {
    classification::LabelledSegment segment;
    char where[160];
    std::snprintf(where, sizeof where, ": class label %lld (%s at %.2f s)",
                  static_cast<long long>(label.id), label.percept_id.c_str(), label.frame_time_s);
    segment.source = store.path() + where;
    classification::decodeSegmentImage(label.patch_png, segment.source, segment);
    segment.attributes.id = label.percept_id;
    segment.attributes.time_s = label.frame_time_s;
    segment.attributes.size_m = {label.size_m[0], label.size_m[1], label.size_m[2]};
    segment.label = label.label;
    segments.push_back(std::move(segment));
  }
  return segments;
}

}  // namespace anchorlab::pipeline
