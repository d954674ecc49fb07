#include <valijson/adapters/nlohmann_json_adapter.hpp>
#include <valijson/schema.hpp>
#include <valijson/schema_parser.hpp>
#include <valijson/validation_results.hpp>
#include <valijson/validator.hpp>

#include <anchorlab/common/json_schema.hpp>

namespace anchorlab {
namespace detail {
extern const char kAnnotationRequestSchemaText[];
extern const char kRunReportSchemaText[];
}  // namespace detail

namespace {

// The schemas a $ref may name, by their $id.
const nlohmann::json* fetchSchema(const std::string& uri) {
  if (uri == "anchorlab:run-report.schema.json") {
    return new nlohmann::json(nlohmann::json::parse(detail::kRunReportSchemaText));
  }
  return nullptr;
}

void freeSchema(const nlohmann::json* document) {
  delete document;
}

// "shown[0].similarities.class" from valijson's context ("<root>", "[shown]", "[0]", …).
std::string whereOf(const std::vector<std::string>& context) {
  std::string where;
  for (const std::string& part : context) {
    if (part == "<root>" || part.size() < 2) {
      continue;
    }
    const std::string inner = part.substr(1, part.size() - 2);
    const bool index = !inner.empty() && inner.find_first_not_of("0123456789") == std::string::npos;
    where += index ? "[" + inner + "]" : (where.empty() ? "" : ".") + inner;
  }
  return where.empty() ? "the document" : where;
}

}  // namespace

struct JsonSchema::Parsed {
  valijson::Schema schema;
};

JsonSchema::JsonSchema(const char* text) : parsed_(std::make_unique<Parsed>()) {
  const nlohmann::json document = nlohmann::json::parse(text);
  valijson::SchemaParser parser;
  const valijson::adapters::NlohmannJsonAdapter adapter(document);
  parser.populateSchema(adapter, parsed_->schema, fetchSchema, freeSchema);
}

JsonSchema::~JsonSchema() = default;

const JsonSchema& JsonSchema::annotationRequest() {
  static const JsonSchema schema(detail::kAnnotationRequestSchemaText);
  return schema;
}

std::string JsonSchema::problem(const nlohmann::json& document) const {
  valijson::Validator validator;
  valijson::ValidationResults results;
  const valijson::adapters::NlohmannJsonAdapter adapter(document);
  if (validator.validate(parsed_->schema, adapter, &results)) {
    return {};
  }
  // valijson lists the innermost problem first, then each enclosing "failed to validate".
  valijson::ValidationResults::Error error;
  results.popError(error);
  return whereOf(error.context) + ": " + error.description;
}

}  // namespace anchorlab
