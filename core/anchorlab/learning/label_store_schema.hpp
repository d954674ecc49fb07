// The label store's file format and connection set-up; used by label_store.cpp only, not part of
// the public API. Failures of SQLite throw sqlite::SqliteFailure, refusals InputError.
#pragma once

#include <string>

#include <sqlite3.h>

namespace anchorlab::learning::store_schema {

/// True when the file is a readable SQLite database without any schema (new or empty). Only
/// reads, so a garbage or truncated file is refused (InputError) before anything is written.
bool checkReadable(sqlite3* db, const std::string& path);

/// Creates the current schema in one transaction; false when another process created one first.
bool createSchema(sqlite3* db);

/// The file's schema version. InputError when it is not an anchorlab label store or is newer
/// than this build. Only reads.
long long checkLabelStore(sqlite3* db, const std::string& path);

/// Brings a store of an older schema to the current one in one transaction.
void migrate(sqlite3* db, const std::string& path);

/// WAL journal, synchronous=NORMAL, foreign keys: the settings every connection needs.
void configure(sqlite3* db);

}  // namespace anchorlab::learning::store_schema
