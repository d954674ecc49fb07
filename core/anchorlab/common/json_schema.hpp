#pragma once

#include <memory>
#include <string>

#include <nlohmann/json.hpp>

namespace anchorlab {

/// One of anchorlab's JSON Schemas (resources/schemas/, compiled in), checked with valijson.
/// Only the keywords of draft 7 are enforced (type, enum, required, additionalProperties,
/// minimum / maximum, maxLength, maxItems, $ref, oneOf, …), which is all the schemas use.
class JsonSchema {
 public:
  /// resources/schemas/annotation-request.schema.json. Built once, on first use; thread-safe.
  static const JsonSchema& annotationRequest();

  /// Empty when `document` conforms; else its first problem as one line, naming where
  /// ("shown[0].similarities.class: Expected number less than or equal to 1").
  std::string problem(const nlohmann::json& document) const;

  ~JsonSchema();
  JsonSchema(const JsonSchema&) = delete;
  JsonSchema& operator=(const JsonSchema&) = delete;

 private:
  explicit JsonSchema(const char* text);
  struct Parsed;
  std::unique_ptr<Parsed> parsed_;
};

}  // namespace anchorlab
