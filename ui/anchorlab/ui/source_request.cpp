#include <array>
#include <utility>

#include <anchorlab/ui/source_request.hpp>

namespace anchorlab::ui {
namespace {

using Kind = SourceRequest::Kind;

const std::array<std::pair<Kind, const char*>, 5> kPrefixes = {
    {{Kind::kBag, "bag"},
     {Kind::kScenario, "scenario"},
     {Kind::kScenarioFile, "scenario-file"},
     {Kind::kSequence, "sequence"},
     {Kind::kPercepts, "percepts"}}};

}  // namespace

QString SourceRequest::toString() const {
  for (const auto& [k, prefix] : kPrefixes) {
    if (k == kind) {
      return QString::fromLatin1(prefix) + QLatin1Char(':') + value;
    }
  }
  return value;
}

bool SourceRequest::fromString(const QString& text, SourceRequest& request) {
  const int colon = text.indexOf(QLatin1Char(':'));
  if (colon <= 0 || colon + 1 >= text.size()) {
    return false;
  }
  const QString prefix = text.left(colon);
  for (const auto& [k, name] : kPrefixes) {
    if (prefix == QLatin1String(name)) {
      request.kind = k;
      request.value = text.mid(colon + 1);
      return true;
    }
  }
  return false;
}

}  // namespace anchorlab::ui
