// The label store's file: its schema, the checks that refuse foreign or newer files, the
// migration of older schemas, and the connection settings.

#include <algorithm>
#include <exception>
#include <string>

#include <sqlite3.h>

#include <anchorlab/common/error.hpp>
#include <anchorlab/learning/label_store.hpp>
#include <anchorlab/learning/label_store_schema.hpp>
#include <anchorlab/learning/sqlite_support.hpp>

namespace anchorlab::learning::store_schema {

using sqlite::exec;
using sqlite::SqliteFailure;
using sqlite::Statement;
using sqlite::Transaction;

namespace {

constexpr const char* kApplication = "anchorlab-labels";

// AUTOINCREMENT so that an id is never handed out twice: an undo that names a removed decision
// can never remove a later one. The partial unique index makes "at most one label 1 per
// decision" a property of the file, not only of this code.
constexpr const char* kSchemaSql = R"sql(
CREATE TABLE meta (
  key TEXT PRIMARY KEY NOT NULL,
  value TEXT NOT NULL
);
CREATE TABLE decisions (
  id INTEGER PRIMARY KEY AUTOINCREMENT,
  annotator TEXT NOT NULL,
  session TEXT NOT NULL,
  frame_time_s REAL NOT NULL,
  percept_id TEXT NOT NULL,
  k_s REAL NOT NULL,
  created TEXT NOT NULL,
  kind TEXT NOT NULL DEFAULT 'unknown'
);
CREATE TABLE labels (
  decision_id INTEGER NOT NULL REFERENCES decisions (id) ON DELETE CASCADE,
  position INTEGER NOT NULL,
  anchor_id TEXT NOT NULL,
  s_class REAL NOT NULL,
  s_color REAL NOT NULL,
  s_position REAL NOT NULL,
  s_size REAL NOT NULL,
  s_time REAL NOT NULL,
  label INTEGER NOT NULL CHECK (label IN (0, 1)),
  PRIMARY KEY (decision_id, position)
);
CREATE UNIQUE INDEX labels_one_match ON labels (decision_id) WHERE label = 1;
)sql";

// Schema 3: what a person said a segment is. The patch is a PNG (RGBA, the mask as alpha) of
// the segment's bounding box, so the store alone is enough to train a classifier.
constexpr const char* kClassLabelsSql = R"sql(
CREATE TABLE class_labels (
  id INTEGER PRIMARY KEY AUTOINCREMENT,
  annotator TEXT NOT NULL,
  session TEXT NOT NULL,
  frame_time_s REAL NOT NULL,
  percept_id TEXT NOT NULL,
  label TEXT NOT NULL CHECK (length(label) > 0),
  size_x_m REAL NOT NULL,
  size_y_m REAL NOT NULL,
  size_z_m REAL NOT NULL,
  patch_png BLOB NOT NULL,
  created TEXT NOT NULL
);
)sql";

std::int64_t schemaObjectCount(sqlite3* db) {
  Statement count(db, "SELECT count(*) FROM sqlite_master");
  count.step();
  return count.integer(0);
}

// Changing the journal mode takes an exclusive lock and may answer SQLITE_BUSY without going
// through the busy handler while another process opens the same new store; try again until
// the busy timeout has passed.
void execRetryingWhileBusy(sqlite3* db, const char* sql) {
  for (int waited_ms = 0;; waited_ms += 10) {
    char* message = nullptr;
    const int code = sqlite3_exec(db, sql, nullptr, nullptr, &message);
    if (code == SQLITE_OK) {
      return;
    }
    const std::string text = message != nullptr ? message : sqlite3_errmsg(db);
    sqlite3_free(message);
    if ((code & 0xff) != SQLITE_BUSY || waited_ms >= sqlite::kBusyTimeoutMs) {
      throw SqliteFailure(text);
    }
    sqlite3_sleep(10);
  }
}

}  // namespace

// True when the file is a readable SQLite database without any schema (new, or empty). Only
// reads: sqlite3_open_v2 reads nothing, so a garbage or truncated file fails here, at its first
// statement, before anything could be written. quick_check reads every page, catching damage
// further in (a fraction of a second even for a large store).
bool checkReadable(sqlite3* db, const std::string& path) {
  try {
    const bool empty = schemaObjectCount(db) == 0;
    Statement check(db, "PRAGMA quick_check(1)");
    if (check.step() && check.text(0) != "ok") {
      std::string problem = check.text(0);  // may span lines; the message is one
      std::replace(problem.begin(), problem.end(), '\n', ' ');
      throw SqliteFailure(problem);
    }
    return empty;
  } catch (const SqliteFailure& failure) {
    throw InputError(path + ": not a SQLite database (" + failure.what() + ")");
  }
}

// Creates the schema in one transaction; false when another process created one first.
bool createSchema(sqlite3* db) {
  Transaction transaction(db);
  if (schemaObjectCount(db) != 0) {
    return false;
  }
  exec(db, kSchemaSql);
  exec(db, kClassLabelsSql);
  Statement meta(db, "INSERT INTO meta (key, value) VALUES (?1, ?2)");
  meta.bind(1, std::string("schema_version"));
  meta.bind(2, std::to_string(LabelStore::kSchemaVersion));
  meta.step();
  meta.reset();
  meta.bind(1, std::string("application"));
  meta.bind(2, std::string(kApplication));
  meta.step();
  transaction.commit();
  return true;
}

// Only reads, so a refused file keeps its bytes. Returns the file's schema version.
long long checkLabelStore(sqlite3* db, const std::string& path) {
  const std::string not_ours = path + ": not an anchorlab label store";
  std::string version_text;
  try {
    Statement has_meta(db, "SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name = ?1");
    has_meta.bind(1, std::string("meta"));
    if (!has_meta.step() || has_meta.integer(0) == 0) {
      throw InputError(not_ours);
    }
    Statement value(db, "SELECT value FROM meta WHERE key = ?1");
    value.bind(1, std::string("application"));
    if (!value.step() || value.text(0) != kApplication) {
      throw InputError(not_ours);
    }
    value.reset();
    value.bind(1, std::string("schema_version"));
    if (!value.step()) {
      throw InputError(not_ours);
    }
    version_text = value.text(0);
  } catch (const SqliteFailure&) {
    // A "meta" table of some other shape.
    throw InputError(not_ours);
  }
  std::size_t used = 0;
  long long version = 0;
  try {
    version = std::stoll(version_text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != version_text.size() || version < 1) {
    throw InputError(path + ": label store has an invalid schema_version '" + version_text + "'");
  }
  if (version > LabelStore::kSchemaVersion) {
    throw InputError(path + ": label store schema " + std::to_string(version) +
                     " is newer than this anchorlab (" +
                     std::to_string(LabelStore::kSchemaVersion) + "); nothing was changed");
  }
  return version;
}

// Brings a store of an older schema to this one in one transaction: a killed process leaves
// it at the old schema, whole, and the next open migrates it again. Re-reads the version
// inside the transaction, since another process may have migrated it meanwhile.
void migrate(sqlite3* db, const std::string& path) {
  Transaction transaction(db);
  const long long version = checkLabelStore(db, path);
  if (version >= LabelStore::kSchemaVersion) {
    return;
  }
  if (version <= 1) {
    // Schema 2: the decision's kind; the decisions of before did not know theirs.
    exec(db, "ALTER TABLE decisions ADD COLUMN kind TEXT NOT NULL DEFAULT 'unknown'");
  }
  if (version <= 2) {
    // Schema 3: class labels, none before.
    exec(db, kClassLabelsSql);
  }
  Statement set(db, "UPDATE meta SET value = ?1 WHERE key = 'schema_version'");
  set.bind(1, std::to_string(LabelStore::kSchemaVersion));
  set.step();
  transaction.commit();
}

void configure(sqlite3* db) {
  // WAL lets readers (training, the GUI) work while a labeller writes. synchronous=NORMAL in WAL
  // mode is durable across a killed process: a commit has reached the operating system before
  // COMMIT returns; only a power loss or OS crash may lose the last commits, never corrupt.
  execRetryingWhileBusy(db, "PRAGMA journal_mode = WAL");
  exec(db, "PRAGMA synchronous = NORMAL");
  exec(db, "PRAGMA foreign_keys = ON");
}

}  // namespace anchorlab::learning::store_schema
