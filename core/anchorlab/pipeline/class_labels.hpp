#pragma once

#include <optional>
#include <string>
#include <vector>

#include <anchorlab/classification/labelled_segment.hpp>
#include <anchorlab/learning/label_store.hpp>
#include <anchorlab/pipeline/snapshot.hpp>

namespace anchorlab::pipeline {

/// The segment of `percept_id` as the snapshot's view shows it: its bounding box cut from the
/// frame's colour image, its mask (the outline's, or its contours filled when the view came
/// without masks) and its size, labelled `label`. Null when the snapshot has no view, no such
/// percept, or an empty outline.
std::optional<classification::LabelledSegment> segmentOfPercept(const Snapshot& snapshot,
                                                                const std::string& percept_id,
                                                                const std::string& label);

/// The class label of `segment` (its label, patch and size) for the store, made by
/// `annotator` in `session` at `frame_time_s`.
learning::ClassLabel classLabelOf(const classification::LabelledSegment& segment,
                                  const std::string& percept_id, double frame_time_s,
                                  const std::string& annotator, const std::string& session);

/// Every class label of `store` as a training segment, oldest first; `source` names the store
/// and the label ("labels.sqlite: class label 4 (p2 at 12.30 s)"). Throws InputError naming
/// the store and the label for a patch that cannot be decoded.
std::vector<classification::LabelledSegment> segmentsOfStore(const learning::LabelStore& store);

}  // namespace anchorlab::pipeline
