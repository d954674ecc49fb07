#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>

#include <sqlite3.h>

#include <anchorlab/common/error.hpp>
#include <anchorlab/learning/label_store.hpp>
#include <anchorlab/learning/label_store_class_labels.hpp>
#include <anchorlab/learning/label_store_schema.hpp>
#include <anchorlab/learning/sqlite_support.hpp>

namespace anchorlab::learning {
namespace {

namespace fs = std::filesystem;

using sqlite::SqliteFailure;
using sqlite::Statement;
using sqlite::Transaction;
using store_schema::checkLabelStore;

// Rows of every decision joined with its candidates, in decision then candidate order.
constexpr const char* kSelectRowsSql =
    "SELECT d.id, d.annotator, d.session, d.frame_time_s, d.percept_id, l.anchor_id, l.s_class, "
    "l.s_color, l.s_position, l.s_size, l.s_time, d.k_s, l.label, d.created, d.kind "
    "FROM decisions AS d JOIN labels AS l ON l.decision_id = d.id ORDER BY d.id, l.position";

// Inserts decisions with two prepared statements, inside the caller's transaction.
class DecisionWriter {
 public:
  explicit DecisionWriter(sqlite3* db)
      : db_(db),
        decision_(db,
                  "INSERT INTO decisions (annotator, session, frame_time_s, percept_id, k_s, "
                  "created, kind) VALUES (?1, ?2, ?3, ?4, ?5, "
                  "COALESCE(?6, strftime('%Y-%m-%dT%H:%M:%fZ', 'now')), ?7)"),
        label_(db,
               "INSERT INTO labels (decision_id, position, anchor_id, s_class, s_color, "
               "s_position, s_size, s_time, label) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9)") {}

  /// `created` empty: now (UTC).
  std::int64_t write(const Decision& decision, const std::string& created) {
    decision_.reset();
    decision_.bind(1, decision.annotator);
    decision_.bind(2, decision.session);
    decision_.bind(3, decision.frame_time_s);
    decision_.bind(4, decision.percept_id);
    decision_.bind(5, decision.k_s);
    if (created.empty()) {
      decision_.bindNull(6);
    } else {
      decision_.bind(6, created);
    }
    decision_.bind(7, decision.kind);
    decision_.step();
    const std::int64_t id = sqlite3_last_insert_rowid(db_);
    std::int64_t position = 0;
    for (const Decision::Candidate& candidate : decision.candidates) {
      label_.reset();
      label_.bind(1, id);
      label_.bind(2, position++);
      label_.bind(3, candidate.anchor_id);
      for (int f = 0; f < anchoring::kFeatureCount; ++f) {
        label_.bind(4 + f, candidate.similarities[static_cast<std::size_t>(f)]);
      }
      label_.bind(9, static_cast<std::int64_t>(candidate.label));
      label_.step();
    }
    return id;
  }

 private:
  sqlite3* db_;
  Statement decision_;
  Statement label_;
};

void validateDecision(const Decision& decision) {
  if (decision.candidates.empty()) {
    throw std::invalid_argument("label store: a decision needs at least one candidate");
  }
  if (decision.kind.empty()) {
    throw std::invalid_argument("label store: a decision needs a kind ('unknown' when unknown)");
  }
  // SQLite stores NaN as NULL, so a non-finite time could not even be written.
  if (!std::isfinite(decision.frame_time_s) || !std::isfinite(decision.k_s)) {
    throw std::invalid_argument("label store: frame_time_s and k_s must be finite");
  }
  int matches = 0;
  for (std::size_t i = 0; i < decision.candidates.size(); ++i) {
    const Decision::Candidate& candidate = decision.candidates[i];
    const std::string which =
        "label store: candidate " + std::to_string(i) + " (anchor '" + candidate.anchor_id + "')";
    if (candidate.label != 0 && candidate.label != 1) {
      throw std::invalid_argument(which + ": label " + std::to_string(candidate.label) +
                                  " is neither 0 nor 1");
    }
    for (int f = 0; f < anchoring::kFeatureCount; ++f) {
      if (!std::isfinite(candidate.similarities[static_cast<std::size_t>(f)])) {
        throw std::invalid_argument(which + ": similarity '" +
                                    anchoring::featureName(static_cast<anchoring::Feature>(f)) +
                                    "' is not finite");
      }
    }
    matches += candidate.label;
  }
  if (matches > 1) {
    throw std::invalid_argument("label store: " + std::to_string(matches) +
                                " candidates are labelled 1; at most one may be");
  }
}

bool sameFile(const std::string& a, const std::string& b) {
  std::error_code error;
  return a == b || fs::equivalent(a, b, error);
}

// Calls visit(LabelRow&&, created) for every row, in decision then candidate order; one
// statement, so one consistent snapshot.
template <typename Visit>
void readRows(sqlite3* db, Visit visit) {
  Statement select(db, kSelectRowsSql);
  while (select.step()) {
    LabelRow row;
    row.decision_id = select.integer(0);
    row.annotator = select.text(1);
    row.session = select.text(2);
    row.frame_time_s = select.real(3);
    row.percept_id = select.text(4);
    row.anchor_id = select.text(5);
    for (int f = 0; f < anchoring::kFeatureCount; ++f) {
      row.similarities[static_cast<std::size_t>(f)] = select.real(6 + f);
    }
    row.k_s = select.real(11);
    row.label = static_cast<int>(select.integer(12));
    row.kind = select.text(14);
    visit(std::move(row), select.text(13));
  }
}

}  // namespace

struct LabelStore::Database {
  sqlite3* handle = nullptr;
  ~Database() { sqlite3_close_v2(handle); }

  static sqlite3* of(const std::unique_ptr<Database>& database) {
    if (!database || database->handle == nullptr) {
      throw std::logic_error("LabelStore: used after being moved from");
    }
    return database->handle;
  }
};

LabelStore::LabelStore(std::string path, std::unique_ptr<Database> database)
    : path_(std::move(path)), database_(std::move(database)) {}
LabelStore::LabelStore(LabelStore&&) noexcept = default;

sqlite3* LabelStore::handle() const {
  return Database::of(database_);
}

LabelStore& LabelStore::operator=(LabelStore&&) noexcept = default;
LabelStore::~LabelStore() = default;

LabelStore LabelStore::open(const std::string& path) {
  if (path.empty()) {
    throw InputError("label store: empty path");
  }
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (fs::exists(status) && !fs::is_regular_file(status)) {
    throw InputError(path + ": not a regular file, cannot be a label store");
  }
  auto database = std::make_unique<Database>();
  if (sqlite3_open_v2(path.c_str(), &database->handle, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE,
                      nullptr) != SQLITE_OK) {
    const std::string message =
        database->handle != nullptr ? sqlite3_errmsg(database->handle) : "out of memory";
    throw InputError(path + ": cannot open (" + message + ")");
  }
  sqlite3* db = database->handle;
  if (sqlite3_db_readonly(db, "main") == 1) {
    // SQLite fell back to reading: no label could be stored, and a store in WAL mode cannot
    // even be read without writing beside it. Said now, not at the first label.
    throw InputError(path + ": read-only; a label store must be one you may write (copy it into "
                            "a folder of yours to add labels or train from it)");
  }
  sqlite3_busy_timeout(db, sqlite::kBusyTimeoutMs);
  const bool empty = store_schema::checkReadable(db, path);
  // Refuses newer or foreign files before anything could be written.
  const bool old_schema = !empty && checkLabelStore(db, path) < LabelStore::kSchemaVersion;
  try {
    store_schema::configure(db);
    // A failure here leaves an empty database, which the next open sets up.
    if (empty && !store_schema::createSchema(db)) {
      checkLabelStore(db, path);
    }
    if (old_schema) {
      store_schema::migrate(db, path);
    }
  } catch (const SqliteFailure& failure) {
    throw InputError(path + ": cannot set up the label store (" + failure.what() + ")");
  }
  return LabelStore(path, std::move(database));
}

std::int64_t LabelStore::addDecision(const Decision& decision) {
  validateDecision(decision);
  sqlite3* db = Database::of(database_);
  try {
    Transaction transaction(db);
    DecisionWriter writer(db);
    const std::int64_t id = writer.write(decision, std::string());
    transaction.commit();
    return id;
  } catch (const SqliteFailure& failure) {
    throw InputError(path_ + ": cannot add the decision (" + failure.what() + ")");
  }
}

std::size_t LabelStore::addDecisions(const std::vector<Decision>& decisions) {
  for (const Decision& decision : decisions) {
    validateDecision(decision);
  }
  sqlite3* db = Database::of(database_);
  try {
    Transaction transaction(db);
    DecisionWriter writer(db);
    for (const Decision& decision : decisions) {
      writer.write(decision, std::string());
    }
    transaction.commit();
  } catch (const SqliteFailure& failure) {
    throw InputError(path_ + ": cannot add the decisions (" + failure.what() + ")");
  }
  return decisions.size();
}

bool LabelStore::removeDecision(std::int64_t decision_id) {
  sqlite3* db = Database::of(database_);
  try {
    // One statement is its own transaction; the labels go with it (ON DELETE CASCADE).
    Statement remove(db, "DELETE FROM decisions WHERE id = ?1");
    remove.bind(1, decision_id);
    remove.step();
    return sqlite3_changes(db) > 0;
  } catch (const SqliteFailure& failure) {
    throw InputError(path_ + ": cannot remove decision " + std::to_string(decision_id) + " (" +
                     failure.what() + ")");
  }
}

std::vector<LabelRow> LabelStore::rows() const {
  std::vector<LabelRow> result;
  try {
    readRows(Database::of(database_),
             [&result](LabelRow&& row, std::string&&) { result.push_back(std::move(row)); });
  } catch (const SqliteFailure& failure) {
    throw InputError(path_ + ": cannot read the labels (" + failure.what() + ")");
  }
  return result;
}

std::vector<LabelledPair> LabelStore::pairs() const {
  std::vector<LabelledPair> result;
  try {
    Statement select(Database::of(database_),
                     "SELECT s_class, s_color, s_position, s_size, s_time, label FROM labels "
                     "ORDER BY decision_id, position");
    while (select.step()) {
      LabelledPair pair;
      for (int f = 0; f < anchoring::kFeatureCount; ++f) {
        pair.similarities[static_cast<std::size_t>(f)] = select.real(f);
      }
      pair.label = static_cast<int>(select.integer(5));
      result.push_back(pair);
    }
  } catch (const SqliteFailure& failure) {
    throw InputError(path_ + ": cannot read the labels (" + failure.what() + ")");
  }
  return result;
}

namespace {

std::size_t countRows(sqlite3* db, const char* sql, const std::string& path) {
  try {
    Statement count(db, sql);
    count.step();
    return static_cast<std::size_t>(count.integer(0));
  } catch (const SqliteFailure& failure) {
    throw InputError(path + ": cannot count (" + failure.what() + ")");
  }
}

}  // namespace

std::size_t LabelStore::decisionCount() const {
  return countRows(Database::of(database_), "SELECT count(*) FROM decisions", path_);
}

std::size_t LabelStore::rowCount() const {
  return countRows(Database::of(database_), "SELECT count(*) FROM labels", path_);
}

std::size_t LabelStore::merge(const LabelStore& other) {
  sqlite3* db = Database::of(database_);
  sqlite3* source = Database::of(other.database_);
  if (&other == this || sameFile(path_, other.path_)) {
    throw InputError(path_ + ": cannot merge a label store into itself");
  }
  // Read everything first, keeping creation times, then write in one transaction.
  struct Copied {
    std::int64_t id;  // in `other`
    Decision decision;
    std::string created;
  };
  std::vector<Copied> decisions;
  try {
    readRows(source, [&decisions](LabelRow&& row, std::string&& created) {
      if (decisions.empty() || row.decision_id != decisions.back().id) {
        Decision decision;
        decision.annotator = std::move(row.annotator);
        decision.session = std::move(row.session);
        decision.frame_time_s = row.frame_time_s;
        decision.percept_id = std::move(row.percept_id);
        decision.k_s = row.k_s;
        decision.kind = std::move(row.kind);
        decisions.push_back({row.decision_id, std::move(decision), std::move(created)});
      }
      decisions.back().decision.candidates.push_back(
          {std::move(row.anchor_id), row.similarities, row.label});
    });
  } catch (const SqliteFailure& failure) {
    throw InputError(other.path_ + ": cannot read the labels (" + failure.what() + ")");
  }
  for (const Copied& copied : decisions) {
    try {
      validateDecision(copied.decision);
    } catch (const std::invalid_argument& invalid) {
      throw InputError(other.path_ + ": " + invalid.what());
    }
  }
  std::vector<ClassLabel> labels;
  try {
    labels = class_labels::readAll(source);
    for (const ClassLabel& label : labels) {
      class_labels::validate(label);
    }
  } catch (const SqliteFailure& failure) {
    throw InputError(other.path_ + ": cannot read the class labels (" + failure.what() + ")");
  } catch (const std::invalid_argument& invalid) {
    throw InputError(other.path_ + ": " + invalid.what());
  }
  try {
    Transaction transaction(db);
    DecisionWriter writer(db);
    for (const Copied& copied : decisions) {
      writer.write(copied.decision, copied.created);
    }
    for (const ClassLabel& label : labels) {
      class_labels::write(db, label, label.created);
    }
    transaction.commit();
  } catch (const SqliteFailure& failure) {
    throw InputError(path_ + ": cannot merge " + other.path_ + " (" + failure.what() + ")");
  }
  return decisions.size();
}

}  // namespace anchorlab::learning
