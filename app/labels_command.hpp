#pragma once

#include <QStringList>

namespace anchorlab::app {

/// `anchorlab labels STORE [--import-csv FILE]… [--merge OTHER]… [--export-csv FILE]`: what a
/// label store holds (decisions, labels, class balance, annotators, sessions), and CSV import,
/// merging of stores and CSV export (learning::LabelStore).
int labelsCommand(const QStringList& arguments);

}  // namespace anchorlab::app
