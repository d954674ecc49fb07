// SQLite helpers shared by the label store's translation units; not part of the public API.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <sqlite3.h>

namespace anchorlab::learning::sqlite {

/// How long a statement waits for another process's write lock (the label command, the GUI)
/// before it fails.
constexpr int kBusyTimeoutMs = 5000;

/// A failed SQLite call; the label store's public functions turn it into an InputError naming
/// the file.
class SqliteFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The last failure on `db` as one line, naming a full disk or a read-only file as such: SQLite
/// says "disk I/O error" when a write is cut short at a file-size limit, which means the same.
inline std::string failureText(sqlite3* db) {
  const std::string message = sqlite3_errmsg(db);
  const int code = sqlite3_extended_errcode(db);
  const int system = sqlite3_system_errno(db);
  // ENOSPC and EFBIG, and a write cut short without errno (a file at its size limit).
  if ((code & 0xff) == SQLITE_FULL || code == SQLITE_IOERR_WRITE ||
      ((code & 0xff) == SQLITE_IOERR && (system == 28 || system == 27))) {
    return "disk full, or the file may not grow: " + message + "; what was stored before is kept";
  }
  if ((code & 0xff) == SQLITE_READONLY) {
    return "read-only: " + message;
  }
  return message;
}

inline void exec(sqlite3* db, const char* sql) {
  char* message = nullptr;
  if (sqlite3_exec(db, sql, nullptr, nullptr, &message) != SQLITE_OK) {
    // The same text as sqlite3_exec's message, with a full disk or read-only file named.
    const std::string text = failureText(db);
    sqlite3_free(message);
    throw SqliteFailure(text);
  }
}

/// A prepared statement, finalized on destruction; failures throw SqliteFailure.
class Statement {
 public:
  Statement(sqlite3* db, const char* sql) : db_(db) {
    if (sqlite3_prepare_v2(db, sql, -1, &statement_, nullptr) != SQLITE_OK) {
      throw SqliteFailure(failureText(db));
    }
  }
  ~Statement() { sqlite3_finalize(statement_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  void bind(int index, double value) { check(sqlite3_bind_double(statement_, index, value)); }
  void bind(int index, std::int64_t value) { check(sqlite3_bind_int64(statement_, index, value)); }
  void bind(int index, const std::string& text) {
    check(sqlite3_bind_text64(statement_, index, text.data(), text.size(), SQLITE_TRANSIENT,
                              SQLITE_UTF8));
  }
  void bindNull(int index) { check(sqlite3_bind_null(statement_, index)); }
  void bindBlob(int index, const std::vector<std::uint8_t>& bytes) {
    check(sqlite3_bind_blob64(statement_, index, bytes.data(), bytes.size(), SQLITE_TRANSIENT));
  }

  /// True when a row is ready, false when the statement is done.
  bool step() {
    const int rc = sqlite3_step(statement_);
    if (rc == SQLITE_ROW) {
      return true;
    }
    if (rc == SQLITE_DONE) {
      return false;
    }
    throw SqliteFailure(failureText(db_));
  }
  void reset() {
    sqlite3_reset(statement_);
    sqlite3_clear_bindings(statement_);
  }

  std::int64_t integer(int column) const { return sqlite3_column_int64(statement_, column); }
  double real(int column) const { return sqlite3_column_double(statement_, column); }
  std::vector<std::uint8_t> blob(int column) const {
    const auto* data = static_cast<const std::uint8_t*>(sqlite3_column_blob(statement_, column));
    const auto size = static_cast<std::size_t>(sqlite3_column_bytes(statement_, column));
    return data != nullptr ? std::vector<std::uint8_t>(data, data + size)
                           : std::vector<std::uint8_t>();
  }
  std::string text(int column) const {
    const auto* data = reinterpret_cast<const char*>(sqlite3_column_text(statement_, column));
    return data != nullptr
               ? std::string(data,
                             static_cast<std::size_t>(sqlite3_column_bytes(statement_, column)))
               : std::string();
  }

 private:
  void check(int rc) const {
    if (rc != SQLITE_OK) {
      throw SqliteFailure(failureText(db_));
    }
  }

  sqlite3* db_;
  sqlite3_stmt* statement_ = nullptr;
};

/// Rolls back unless committed, so an exception anywhere inside leaves the file as it was.
class Transaction {
 public:
  explicit Transaction(sqlite3* db) : db_(db) { exec(db, "BEGIN IMMEDIATE"); }
  ~Transaction() {
    if (!committed_) {
      sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    }
  }
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  void commit() {
    exec(db_, "COMMIT");
    committed_ = true;
  }

 private:
  sqlite3* db_;
  bool committed_ = false;
};

}  // namespace anchorlab::learning::sqlite
