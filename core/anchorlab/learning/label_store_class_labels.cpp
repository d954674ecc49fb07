// The label store's class labels (schema 3): what a person said a segment is, with its patch.

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include <sqlite3.h>

#include <anchorlab/common/error.hpp>
#include <anchorlab/common/label_name.hpp>
#include <anchorlab/learning/label_store.hpp>
#include <anchorlab/learning/label_store_class_labels.hpp>
#include <anchorlab/learning/sqlite_support.hpp>

namespace anchorlab::learning {

using sqlite::SqliteFailure;
using sqlite::Statement;
using sqlite::Transaction;

namespace class_labels {

void validate(const ClassLabel& label) {
  const std::string& text = label.label;
  if (!isPortableLabel(text)) {
    throw std::invalid_argument("label store: class label '" + text +
                                "' must be a non-empty name without surrounding blanks, "
                                "commas, quotes or line breaks");
  }
  if (label.patch_png.empty()) {
    throw std::invalid_argument("label store: class label '" + text + "' has no patch image");
  }
  if (!std::isfinite(label.frame_time_s)) {
    throw std::invalid_argument("label store: class label '" + text + "': frame_time_s not finite");
  }
  for (double extent : label.size_m) {
    if (!std::isfinite(extent) || extent < 0.0) {
      throw std::invalid_argument("label store: class label '" + text +
                                  "': sizes must be finite and ≥ 0");
    }
  }
}

std::int64_t write(sqlite3* db, const ClassLabel& label, const std::string& created) {
  Statement insert(db,
                   "INSERT INTO class_labels (annotator, session, frame_time_s, percept_id, label, "
                   "size_x_m, size_y_m, size_z_m, patch_png, created) VALUES (?1, ?2, ?3, ?4, "
                   "?5, ?6, ?7, ?8, ?9, COALESCE(?10, strftime('%Y-%m-%dT%H:%M:%fZ', 'now')))");
  insert.bind(1, label.annotator);
  insert.bind(2, label.session);
  insert.bind(3, label.frame_time_s);
  insert.bind(4, label.percept_id);
  insert.bind(5, label.label);
  for (int i = 0; i < 3; ++i) {
    insert.bind(6 + i, label.size_m[static_cast<std::size_t>(i)]);
  }
  insert.bindBlob(9, label.patch_png);
  if (created.empty()) {
    insert.bindNull(10);
  } else {
    insert.bind(10, created);
  }
  insert.step();
  return sqlite3_last_insert_rowid(db);
}

std::vector<ClassLabel> readAll(sqlite3* db) {
  std::vector<ClassLabel> result;
  Statement select(db,
                   "SELECT id, annotator, session, frame_time_s, percept_id, label, size_x_m, "
                   "size_y_m, size_z_m, patch_png, created FROM class_labels ORDER BY id");
  while (select.step()) {
    ClassLabel label;
    label.id = select.integer(0);
    label.annotator = select.text(1);
    label.session = select.text(2);
    label.frame_time_s = select.real(3);
    label.percept_id = select.text(4);
    label.label = select.text(5);
    for (int i = 0; i < 3; ++i) {
      label.size_m[static_cast<std::size_t>(i)] = select.real(6 + i);
    }
    label.patch_png = select.blob(9);
    label.created = select.text(10);
    result.push_back(std::move(label));
  }
  return result;
}

}  // namespace class_labels

std::int64_t LabelStore::addClassLabel(const ClassLabel& label) {
  class_labels::validate(label);
  sqlite3* db = handle();
  try {
    Transaction transaction(db);
    const std::int64_t id = class_labels::write(db, label, std::string());
    transaction.commit();
    return id;
  } catch (const SqliteFailure& failure) {
    throw InputError(path_ + ": cannot add the class label (" + failure.what() + ")");
  }
}

bool LabelStore::removeClassLabel(std::int64_t id) {
  sqlite3* db = handle();
  try {
    Statement remove(db, "DELETE FROM class_labels WHERE id = ?1");
    remove.bind(1, id);
    remove.step();
    return sqlite3_changes(db) > 0;
  } catch (const SqliteFailure& failure) {
    throw InputError(path_ + ": cannot remove class label " + std::to_string(id) + " (" +
                     failure.what() + ")");
  }
}

std::vector<ClassLabel> LabelStore::classLabels() const {
  try {
    return class_labels::readAll(handle());
  } catch (const SqliteFailure& failure) {
    throw InputError(path_ + ": cannot read the class labels (" + failure.what() + ")");
  }
}

std::size_t LabelStore::classLabelCount() const {
  try {
    Statement count(handle(), "SELECT count(*) FROM class_labels");
    count.step();
    return static_cast<std::size_t>(count.integer(0));
  } catch (const SqliteFailure& failure) {
    throw InputError(path_ + ": cannot count (" + failure.what() + ")");
  }
}

}  // namespace anchorlab::learning
