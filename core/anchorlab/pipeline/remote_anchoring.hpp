#pragma once

#include <memory>
#include <string>
#include <vector>

#include <anchorlab/pipeline/annotation_protocol.hpp>
#include <anchorlab/pipeline/snapshot.hpp>

namespace anchorlab::pipeline {

/// An anchoring system that runs in another process (`anchorlab ros`), as the window's monitor
/// mode sees it: its snapshots as they come, and annotation requests answered by it. The
/// transport (ROS topics) lives outside the core; implementations are thread-safe.
class RemoteAnchoring {
 public:
  virtual ~RemoteAnchoring() = default;

  /// Where the snapshots come from, for titles and messages (e.g. "ros:/anchorlab").
  virtual std::string name() const = 0;
  /// What it waits for ("waiting for /anchorlab/snapshot (no publisher)"), or "receiving".
  virtual std::string status() const = 0;
  /// The snapshots completed since the last call, oldest first; never blocks.
  virtual std::vector<std::shared_ptr<const Snapshot>> takeSnapshots() = 0;
  /// Problems since the last call (a document that did not parse), one line each.
  virtual std::vector<std::string> takeWarnings() = 0;
  /// Sends `request` (its client and id are filled in) and waits up to `timeout_s` for the
  /// reply. Throws InputError when none comes in time.
  virtual AnnotationReply ask(AnnotationRequest request, double timeout_s) = 0;
};

}  // namespace anchorlab::pipeline
