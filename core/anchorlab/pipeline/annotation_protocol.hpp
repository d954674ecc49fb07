#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <anchorlab/anchoring/anchoring_system.hpp>
#include <anchorlab/learning/label_store.hpp>
#include <anchorlab/pipeline/annotation_session.hpp>
#include <anchorlab/pipeline/snapshot.hpp>

namespace anchorlab::pipeline {

/// Annotation against an anchoring system in another process (monitor mode, DESIGN.md §2): the
/// monitor asks, the process that runs the system answers. Both are JSON documents
/// (resources/schemas/annotation-request.schema.json, annotation-reply.schema.json); the labels
/// travel back in the reply and are stored where the monitor runs.
struct AnnotationRequest {
  /// "freeze" (stop taking frames, so the newest stays annotatable), "resume", "candidates",
  /// "decide", "undo" or "redo".
  std::string op;
  /// Who asks (one monitor among several) and the request's number, echoed in the reply.
  std::string client;
  std::uint64_t id = 0;
  /// candidates / decide: the frame and percept.
  std::size_t frame = 0;
  std::string percept;
  /// candidates: how many, and the window k (none: every anchor).
  std::size_t count = 3;
  std::optional<double> window_k_s;
  /// decide: the candidates shown, the chosen anchor (none: a new object) and k. Who decided
  /// is written by the monitor, which stores the labels.
  std::vector<anchoring::Candidate> shown;
  std::optional<std::string> chosen;
  double k_s = 0.0;
};

/// The answer to one request.
struct AnnotationReply {
  std::string client;
  std::uint64_t id = 0;
  std::string op;
  /// False with `error` (one line) when the request could not be done.
  bool ok = true;
  std::string error;
  /// candidates: best first.
  std::vector<anchoring::Candidate> candidates;
  /// decide and redo: the labels to store; undo: those to remove (the newest stored).
  std::optional<learning::Decision> labels;
  /// undo / redo: whether there was anything to undo or redo.
  bool changed = false;
  /// decide / undo / redo: the frame's new snapshot, when it changed; in the document as
  /// liveSnapshotJson (without particles or images, which the receiver has).
  std::shared_ptr<const Snapshot> snapshot;
  /// The session's counts after the request, and whether undo / redo can do anything.
  AnnotationSession::Counts counts;
  bool can_undo = false;
  bool can_redo = false;
  /// Whether the system is frozen after the request.
  bool frozen = false;
};

nlohmann::json requestJson(const AnnotationRequest& request);
/// Throws InputError naming `source` for a document that is not a request.
AnnotationRequest requestFromJson(const nlohmann::json& document, const std::string& source);
nlohmann::json replyJson(const AnnotationReply& reply);
/// Throws InputError naming `source` for a document that is not a reply.
AnnotationReply replyFromJson(const nlohmann::json& document, const std::string& source);

/// The answering side: an annotation session without a store on the system's own thread. Call
/// beforeFrame / afterFrame around every frame, and handle() for each request between frames.
class AnnotationServer {
 public:
  AnnotationServer();

  /// Whether a monitor froze the system (then the owner takes no new frames).
  bool frozen() const { return frozen_; }
  /// Applies the corrections of decisions about earlier frames (AnnotationSession::
  /// applyCorrections) and keeps `system` as it is before its next frame. Returns one line per
  /// correction applied.
  std::vector<std::string> beforeFrame(anchoring::AnchoringSystem& system);
  void afterFrame(std::vector<anchoring::Percept> percepts, anchoring::FrameDecision decision,
                  std::shared_ptr<const Snapshot> snapshot);
  /// Does `request` on `system`; never throws: a bad request is a reply with ok false.
  AnnotationReply handle(const AnnotationRequest& request, anchoring::AnchoringSystem& system);

 private:
  AnnotationSession session_;
  bool frozen_ = false;
};

}  // namespace anchorlab::pipeline
