// The label store's class labels, shared by label_store.cpp (merging) and
// label_store_class_labels.cpp; not part of the public API.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <sqlite3.h>

#include <anchorlab/learning/label_store.hpp>

namespace anchorlab::learning::class_labels {

/// Throws std::invalid_argument for a label LabelStore::addClassLabel refuses.
void validate(const ClassLabel& label);
/// Inserts `label` inside the caller's transaction (`created` empty: now) and returns its id.
/// Failures throw sqlite::SqliteFailure.
std::int64_t write(sqlite3* db, const ClassLabel& label, const std::string& created);
/// Every class label, oldest first. Failures throw sqlite::SqliteFailure.
std::vector<ClassLabel> readAll(sqlite3* db);

}  // namespace anchorlab::learning::class_labels
