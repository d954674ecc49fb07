#include <algorithm>

#include <anchorlab/common/error.hpp>
#include <anchorlab/common/json_schema.hpp>
#include <anchorlab/pipeline/request_gate.hpp>

namespace anchorlab::pipeline {
namespace {

// Publishers remembered at most: beyond this, the longest-idle buckets are dropped, so a graph
// of ever-new node names cannot grow the map without bound.
constexpr std::size_t kMaxPublishers = 256;

}  // namespace

RequestGate::RequestGate(RequestLimits limits) : limits_(limits) {}

bool RequestGate::withinRate(const std::string& publisher, double now_s) {
  auto found = buckets_.find(publisher);
  if (found == buckets_.end()) {
    if (buckets_.size() >= kMaxPublishers) {
      buckets_.erase(std::min_element(buckets_.begin(), buckets_.end(),
                                      [](const auto& a, const auto& b) {
                                        return a.second.last_s < b.second.last_s;
                                      }));
    }
    found = buckets_.emplace(publisher, Bucket{limits_.burst, now_s}).first;
  }
  Bucket& bucket = found->second;
  const double elapsed = std::max(0.0, now_s - bucket.last_s);
  bucket.tokens = std::min(limits_.burst, bucket.tokens + elapsed * limits_.per_second);
  bucket.last_s = std::max(bucket.last_s, now_s);
  if (bucket.tokens < 1.0) {
    return false;
  }
  bucket.tokens -= 1.0;
  return true;
}

std::optional<AnnotationRequest> RequestGate::admit(const std::string& text,
                                                    const std::string& publisher, double now_s,
                                                    const std::string& source,
                                                    std::string& refusal) {
  refusal.clear();
  // The rate first: a flood costs one map lookup a message, not a parse.
  if (!withinRate(publisher, now_s)) {
    ++refused_;
    refusal = source + ": more than " + std::to_string(static_cast<int>(limits_.per_second)) +
              " requests a second from " + publisher + "; dropped";
    return std::nullopt;
  }
  try {
    const nlohmann::json document = parseBoundedJson(text, limits_.bounds, source);
    if (const std::string problem = JsonSchema::annotationRequest().problem(document);
        !problem.empty()) {
      throw InputError(source + ": not a valid annotation request: " + problem);
    }
    return requestFromJson(document, source);
  } catch (const InputError& e) {
    ++refused_;
    // Field names in a schema problem come from the message.
    refusal = printableLine(e.what());
    return std::nullopt;
  }
}

}  // namespace anchorlab::pipeline
