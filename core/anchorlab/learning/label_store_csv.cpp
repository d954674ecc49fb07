// LabelStore's CSV export and import (RFC 4180 quoting).

#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>
#include <unordered_map>
#include <vector>

#include <anchorlab/common/atomic_file.hpp>
#include <anchorlab/common/error.hpp>
#include <anchorlab/learning/label_store.hpp>

namespace anchorlab::learning {
namespace {

enum Column : std::size_t {
  kDecisionId,
  kAnnotator,
  kSession,
  kFrameTime,
  kPerceptId,
  kAnchorId,
  kFirstSimilarity,  // s_class, then s_color, s_position, s_size, s_time
  kKs = kFirstSimilarity + anchoring::kFeatureCount,
  kLabel,
  kKind,  // since schema 2; CSV files of older builds end at kLabel
  kColumnCount
};
// Columns of the CSV files that older builds (label store schema 1) wrote.
constexpr std::size_t kOldColumnCount = kKind;

const std::array<std::string, kColumnCount>& columnNames() {
  static const std::array<std::string, kColumnCount> names = {
      "decision_id", "annotator",  "session", "frame_time_s", "percept_id", "anchor_id", "s_class",
      "s_color",     "s_position", "s_size",  "s_time",       "k_s",        "label",     "kind"};
  return names;
}

/// The header of the first `columns` columns.
std::string headerLine(std::size_t columns = kColumnCount) {
  std::string line;
  for (std::size_t c = 0; c < columns; ++c) {
    line += (line.empty() ? "" : ",") + columnNames()[c];
  }
  return line;
}

// Shortest text that reads back as the same double (std::to_chars guarantees the round trip),
// and independent of the C locale, which a Qt application sets from the environment.
void appendNumber(std::string& out, double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

void appendText(std::string& out, const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) {
    out += text;
    return;
  }
  out += '"';
  for (const char c : text) {
    out += c;
    if (c == '"') {
      out += '"';
    }
  }
  out += '"';
}

struct CsvField {
  std::string text;
  std::size_t line = 0;  // where the field starts (quoted fields may span lines)
};

// Reads RFC 4180 records: quoted fields may hold commas, doubled quotes and line breaks; records
// end with LF or CRLF; blank lines are skipped.
class CsvReader {
 public:
  CsvReader(const std::string& text, const std::string& file) : text_(text), file_(file) {
    if (text_.compare(0, 3, "\xEF\xBB\xBF") == 0) {
      at_ = 3;  // a UTF-8 byte order mark, as spreadsheets write
    }
  }

  /// False at the end of the text.
  bool next(std::vector<CsvField>& record) {
    record.clear();
    while (at_ < text_.size() && lineBreakLength() > 0) {
      at_ += lineBreakLength();
      ++line_;
    }
    if (at_ >= text_.size()) {
      return false;
    }
    for (;;) {
      record.push_back(readField(record.size()));
      if (at_ < text_.size() && text_[at_] == ',') {
        ++at_;
        continue;
      }
      if (at_ < text_.size()) {
        at_ += lineBreakLength();
        ++line_;
      }
      return true;
    }
  }

 private:
  std::size_t lineBreakLength() const {
    if (text_[at_] == '\n') {
      return 1;
    }
    return text_.compare(at_, 2, "\r\n") == 0 ? 2 : 0;
  }
  bool atFieldEnd() const {
    return at_ >= text_.size() || text_[at_] == ',' || lineBreakLength() > 0;
  }
  std::string where(std::size_t index) const {
    return index < kColumnCount ? "column " + columnNames()[index]
                                : "field " + std::to_string(index + 1);
  }

  CsvField readField(std::size_t index) {
    CsvField field;
    field.line = line_;
    if (at_ < text_.size() && text_[at_] == '"') {
      for (++at_;; ++at_) {
        if (at_ >= text_.size()) {
          throw InputError(file_ + ":" + std::to_string(field.line) + ": " + where(index) +
                           ": unterminated quoted field");
        }
        const char c = text_[at_];
        if (c == '"') {
          if (text_.compare(at_, 2, "\"\"") != 0) {
            break;
          }
          ++at_;
        } else if (c == '\n') {
          ++line_;
        }
        field.text += c;
      }
      ++at_;
      if (!atFieldEnd()) {
        throw InputError(file_ + ":" + std::to_string(line_) + ": " + where(index) +
                         ": text after the closing quote");
      }
      return field;
    }
    for (; !atFieldEnd(); ++at_) {
      if (text_[at_] == '"') {
        throw InputError(file_ + ":" + std::to_string(line_) + ": " + where(index) +
                         ": a quote in an unquoted field (quote the field and double the quote)");
      }
      field.text += text_[at_];
    }
    return field;
  }

  const std::string& text_;
  const std::string& file_;
  std::size_t at_ = 0;
  std::size_t line_ = 1;
};

class RowParser {
 public:
  explicit RowParser(const std::string& file) : file_(file) {}

  [[noreturn]] void fail(const CsvField& field, std::size_t column,
                         const std::string& problem) const {
    throw InputError(file_ + ":" + std::to_string(field.line) + ": column " +
                     columnNames()[column] + ": " + problem);
  }

  std::int64_t integer(const CsvField& field, std::size_t column) const {
    std::int64_t value = 0;
    const char* end = field.text.data() + field.text.size();
    const auto result = std::from_chars(field.text.data(), end, value);
    if (field.text.empty() || result.ec != std::errc() || result.ptr != end) {
      fail(field, column, "'" + field.text + "' is not an integer");
    }
    return value;
  }

  double number(const CsvField& field, std::size_t column) const {
    double value = 0.0;
    const char* end = field.text.data() + field.text.size();
    const auto result = std::from_chars(field.text.data(), end, value);
    if (field.text.empty() || result.ec != std::errc() || result.ptr != end ||
        !std::isfinite(value)) {
      fail(field, column, "'" + field.text + "' is not a finite number");
    }
    return value;
  }

  int label(const CsvField& field) const {
    if (field.text != "0" && field.text != "1") {
      fail(field, kLabel, "'" + field.text + "' is neither 0 nor 1");
    }
    return field.text == "1" ? 1 : 0;
  }

 private:
  const std::string& file_;
};

// A decision being assembled from its rows, with the lines needed for error messages.
struct PendingDecision {
  Decision decision;
  std::int64_t csv_id = 0;
  std::size_t first_line = 0;
  std::size_t match_line = 0;  // 0: no candidate labelled 1 yet
};

}  // namespace

void LabelStore::exportCsv(const std::string& csv_path) const {
  std::error_code error;
  if (std::filesystem::equivalent(csv_path, path_, error)) {
    throw InputError(csv_path + ": is the label store itself; choose another file for the CSV");
  }
  std::string out = headerLine() + "\n";
  for (const LabelRow& row : rows()) {
    out += std::to_string(row.decision_id);
    out += ',';
    appendText(out, row.annotator);
    out += ',';
    appendText(out, row.session);
    out += ',';
    appendNumber(out, row.frame_time_s);
    out += ',';
    appendText(out, row.percept_id);
    out += ',';
    appendText(out, row.anchor_id);
    for (const double similarity : row.similarities) {
      out += ',';
      appendNumber(out, similarity);
    }
    out += ',';
    appendNumber(out, row.k_s);
    out += ',';
    out += row.label == 1 ? '1' : '0';
    out += ',';
    appendText(out, row.kind);
    out += '\n';
  }
  writeFileAtomically(csv_path, out);
}

std::size_t LabelStore::importCsv(const std::string& csv_path) {
  std::string text;
  {
    std::ifstream in(csv_path, std::ios::binary);
    if (!in) {
      throw InputError(csv_path + ": cannot read (" + std::strerror(errno) + ")");
    }
    std::ostringstream buffer;
    buffer << in.rdbuf();
    if (in.bad()) {
      throw InputError(csv_path + ": read failed");
    }
    text = buffer.str();
  }
  CsvReader reader(text, csv_path);
  std::vector<CsvField> record;
  if (!reader.next(record)) {
    throw InputError(csv_path + ":1: empty file; expected the header " + headerLine());
  }
  std::string found;
  for (const CsvField& field : record) {
    found += (found.empty() ? "" : ",") + field.text;
  }
  const std::size_t columns = record.size();
  if ((found != headerLine() || columns != kColumnCount) &&
      (found != headerLine(kOldColumnCount) || columns != kOldColumnCount)) {
    throw InputError(csv_path + ":" + std::to_string(record.front().line) + ": header: expected '" +
                     headerLine() + "' (or, from older builds, without ',kind'), found '" + found +
                     "'");
  }

  const RowParser parse(csv_path);
  std::vector<PendingDecision> pending;
  std::unordered_map<std::int64_t, std::size_t> index_of;
  while (reader.next(record)) {
    const std::size_t line = record.front().line;
    if (record.size() != columns) {
      throw InputError(csv_path + ":" + std::to_string(line) + ": expected " +
                       std::to_string(columns) + " fields, found " + std::to_string(record.size()));
    }
    const std::int64_t csv_id = parse.integer(record[kDecisionId], kDecisionId);
    Decision fields;
    fields.annotator = record[kAnnotator].text;
    fields.session = record[kSession].text;
    fields.frame_time_s = parse.number(record[kFrameTime], kFrameTime);
    fields.percept_id = record[kPerceptId].text;
    fields.k_s = parse.number(record[kKs], kKs);
    if (columns == kColumnCount) {
      fields.kind = record[kKind].text;
      if (fields.kind.empty()) {
        parse.fail(record[kKind], kKind, "empty; 'unknown' when the kind is not known");
      }
    }
    Decision::Candidate candidate;
    candidate.anchor_id = record[kAnchorId].text;
    for (std::size_t f = 0; f < candidate.similarities.size(); ++f) {
      candidate.similarities[f] = parse.number(record[kFirstSimilarity + f], kFirstSimilarity + f);
    }
    candidate.label = parse.label(record[kLabel]);

    const auto [found_at, added] = index_of.emplace(csv_id, pending.size());
    if (added) {
      PendingDecision decision;
      decision.decision = std::move(fields);
      decision.csv_id = csv_id;
      decision.first_line = line;
      pending.push_back(std::move(decision));
    } else {
      // Every row of a decision repeats the decision's own fields; they must agree.
      const PendingDecision& first = pending[found_at->second];
      const Decision& d = first.decision;
      const std::pair<bool, std::size_t> checks[] = {
          {fields.annotator == d.annotator, kAnnotator},
          {fields.session == d.session, kSession},
          {fields.frame_time_s == d.frame_time_s, kFrameTime},
          {fields.percept_id == d.percept_id, kPerceptId},
          {fields.k_s == d.k_s, kKs},
          {fields.kind == d.kind, columns == kColumnCount ? kKind : kKs}};
      for (const auto& [same, column] : checks) {
        if (!same) {
          parse.fail(record[column], column,
                     "differs from line " + std::to_string(first.first_line) + " of decision " +
                         std::to_string(csv_id));
        }
      }
    }
    PendingDecision& decision = pending[found_at->second];
    if (candidate.label == 1) {
      if (decision.match_line != 0) {
        parse.fail(record[kLabel], kLabel,
                   "decision " + std::to_string(csv_id) +
                       " already has a candidate labelled 1 (line " +
                       std::to_string(decision.match_line) + ")");
      }
      decision.match_line = line;
    }
    decision.decision.candidates.push_back(std::move(candidate));
  }

  std::vector<Decision> decisions;
  decisions.reserve(pending.size());
  for (PendingDecision& decision : pending) {
    decisions.push_back(std::move(decision.decision));
  }
  return addDecisions(decisions);
}

}  // namespace anchorlab::learning
