#include <algorithm>
#include <exception>

#include <anchorlab/common/error.hpp>
#include <anchorlab/pipeline/annotation_protocol.hpp>
#include <anchorlab/pipeline/snapshot_json.hpp>

namespace anchorlab::pipeline {
namespace {

using nlohmann::json;

const char* const kOps[] = {"freeze", "resume", "candidates", "decide", "undo", "redo"};

json optionalJson(const std::optional<std::string>& value) {
  return value ? json(*value) : json(nullptr);
}

}  // namespace

json requestJson(const AnnotationRequest& request) {
  json shown = json::array();
  for (const anchoring::Candidate& candidate : request.shown) {
    shown.push_back(candidateJson(candidate));
  }
  return {{"op", request.op},
          {"client", request.client},
          {"id", request.id},
          {"frame", request.frame},
          {"percept", request.percept},
          {"count", request.count},
          {"window_k", request.window_k_s ? json(*request.window_k_s) : json(nullptr)},
          {"shown", std::move(shown)},
          {"chosen", optionalJson(request.chosen)},
          {"k", request.k_s}};
}

AnnotationRequest requestFromJson(const json& document, const std::string& source) {
  AnnotationRequest request;
  try {
    request.op = document.at("op").get<std::string>();
    request.client = document.at("client").get<std::string>();
    request.id = document.at("id").get<std::uint64_t>();
    request.frame = document.at("frame").get<std::size_t>();
    request.percept = document.at("percept").get<std::string>();
    request.count = document.at("count").get<std::size_t>();
    if (!document.at("window_k").is_null()) {
      request.window_k_s = document.at("window_k").get<double>();
    }
    for (const json& candidate : document.at("shown")) {
      request.shown.push_back(candidateFromJson(candidate, source));
    }
    if (!document.at("chosen").is_null()) {
      request.chosen = document.at("chosen").get<std::string>();
    }
    request.k_s = document.at("k").get<double>();
  } catch (const json::exception& e) {
    throw InputError(source + ": not a valid annotation request: " + e.what());
  }
  if (std::none_of(std::begin(kOps), std::end(kOps),
                   [&](const char* op) { return request.op == op; })) {
    throw InputError(source + ": unknown annotation request '" + request.op + "'");
  }
  return request;
}

json replyJson(const AnnotationReply& reply) {
  json candidates = json::array();
  for (const anchoring::Candidate& candidate : reply.candidates) {
    candidates.push_back(candidateJson(candidate));
  }
  return {{"client", reply.client},
          {"id", reply.id},
          {"op", reply.op},
          {"ok", reply.ok},
          {"error", reply.error},
          {"candidates", std::move(candidates)},
          {"labels", reply.labels ? decisionJson(*reply.labels) : json(nullptr)},
          {"changed", reply.changed},
          {"snapshot", reply.snapshot ? liveSnapshotJson(*reply.snapshot) : json(nullptr)},
          {"counts",
           {{"decisions", reply.counts.decisions},
            {"labels", reply.counts.labels},
            {"matches", reply.counts.matches},
            {"non_matches", reply.counts.non_matches}}},
          {"can_undo", reply.can_undo},
          {"can_redo", reply.can_redo},
          {"frozen", reply.frozen}};
}

AnnotationReply replyFromJson(const json& document, const std::string& source) {
  AnnotationReply reply;
  try {
    reply.client = document.at("client").get<std::string>();
    reply.id = document.at("id").get<std::uint64_t>();
    reply.op = document.at("op").get<std::string>();
    reply.ok = document.at("ok").get<bool>();
    reply.error = document.at("error").get<std::string>();
    for (const json& candidate : document.at("candidates")) {
      reply.candidates.push_back(candidateFromJson(candidate, source));
    }
    if (!document.at("labels").is_null()) {
      reply.labels = decisionFromJson(document.at("labels"), source);
    }
    reply.changed = document.at("changed").get<bool>();
    if (!document.at("snapshot").is_null()) {
      reply.snapshot = std::make_shared<const Snapshot>(
          snapshotFromJson(document.at("snapshot"), source + ": snapshot"));
    }
    const json& counts = document.at("counts");
    reply.counts.decisions = counts.at("decisions").get<std::size_t>();
    reply.counts.labels = counts.at("labels").get<std::size_t>();
    reply.counts.matches = counts.at("matches").get<std::size_t>();
    reply.counts.non_matches = counts.at("non_matches").get<std::size_t>();
    reply.can_undo = document.at("can_undo").get<bool>();
    reply.can_redo = document.at("can_redo").get<bool>();
    reply.frozen = document.at("frozen").get<bool>();
  } catch (const json::exception& e) {
    throw InputError(source + ": not a valid annotation reply: " + e.what());
  }
  return reply;
}

AnnotationServer::AnnotationServer() : session_(AnnotationSession::Params{}) {}

std::vector<std::string> AnnotationServer::beforeFrame(anchoring::AnchoringSystem& system) {
  std::vector<std::string> corrections = session_.applyCorrections(system);
  session_.beforeFrame(system);
  return corrections;
}

void AnnotationServer::afterFrame(std::vector<anchoring::Percept> percepts,
                                  anchoring::FrameDecision decision,
                                  std::shared_ptr<const Snapshot> snapshot) {
  session_.afterFrame(std::move(percepts), std::move(decision), std::move(snapshot));
}

AnnotationReply AnnotationServer::handle(const AnnotationRequest& request,
                                         anchoring::AnchoringSystem& system) {
  AnnotationReply reply;
  reply.client = request.client;
  reply.id = request.id;
  reply.op = request.op;
  try {
    if (request.op == "freeze" || request.op == "resume") {
      frozen_ = request.op == "freeze";
    } else if (request.op == "candidates" || request.op == "decide") {
      if (!session_.hasFrame()) {
        throw std::invalid_argument("no frame processed yet");
      }
      if (!session_.canAnnotate(request.frame)) {
        // The monitor asked about a frame the node no longer keeps.
        throw std::invalid_argument("frame " + std::to_string(request.frame + 1) +
                                    " is no longer kept (the newest is " +
                                    std::to_string(session_.frame() + 1) +
                                    "); choose the segment in a later frame");
      }
      if (request.op == "candidates") {
        reply.candidates =
            session_.candidatesAt(request.frame, request.percept,
                                  std::max<std::size_t>(1, request.count), request.window_k_s);
      } else {
        reply.snapshot = session_.decideAt(system, request.frame, request.percept, request.shown,
                                           request.chosen, request.k_s);
        reply.changed = true;
        reply.labels = *session_.newestLabels();
      }
    } else {
      // undo / redo: the labels the monitor removes are the newest before an undo.
      const learning::Decision* before = session_.newestLabels();
      const std::optional<learning::Decision> undone =
          before ? std::optional<learning::Decision>(*before) : std::nullopt;
      const AnnotationSession::Change change =
          request.op == "undo" ? session_.undo(system) : session_.redo(system);
      reply.changed = change.done;
      if (change.done) {
        reply.labels = request.op == "undo"
                           ? undone
                           : std::optional<learning::Decision>(*session_.newestLabels());
      }
      reply.snapshot = change.snapshot;
    }
  } catch (const std::exception& e) {
    reply.ok = false;
    reply.error = e.what();
  }
  reply.counts = session_.counts();
  reply.can_undo = session_.canUndo();
  reply.can_redo = session_.canRedo();
  reply.frozen = frozen_;
  return reply;
}

}  // namespace anchorlab::pipeline
