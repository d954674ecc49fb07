#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <string>

#include <anchorlab/common/bounded_json.hpp>
#include <anchorlab/pipeline/annotation_protocol.hpp>

namespace anchorlab::pipeline {

/// What the node accepts on its request topic (README "What the node listens to").
struct RequestLimits {
  /// Size and nesting of one message, checked before it is parsed.
  JsonBounds bounds;
  /// Requests a second each publisher may send on average, and how many at once (a token
  /// bucket per publishing node): a window sends a few a second while a person annotates.
  double per_second = 20.0;
  double burst = 40.0;
};

/// The node's door for annotation requests from anyone on the ROS graph. Each message is
/// bounded in size and nesting, must be UTF-8, must be valid against
/// annotation-request.schema.json, and its publisher must be within its rate; only then is it
/// read as an AnnotationRequest. Nothing in a request names a file or a command: the protocol
/// has none, and the schema refuses any field it does not list.
class RequestGate {
 public:
  explicit RequestGate(RequestLimits limits = {});

  /// The request in `text` from `publisher` (the sending node's name) at `now_s` (a monotonic
  /// clock, seconds), or nullopt with `refusal` set to one line naming `source` and what is
  /// wrong. The refusal never quotes the message's bytes.
  std::optional<AnnotationRequest> admit(const std::string& text, const std::string& publisher,
                                         double now_s, const std::string& source,
                                         std::string& refusal);

  /// Messages refused since construction, for any reason.
  std::size_t refusedCount() const { return refused_; }

 private:
  struct Bucket {
    double tokens = 0.0;
    double last_s = 0.0;
  };
  bool withinRate(const std::string& publisher, double now_s);

  RequestLimits limits_;
  std::map<std::string, Bucket> buckets_;
  std::size_t refused_ = 0;
};

}  // namespace anchorlab::pipeline
