#pragma once

#include <QStringList>

namespace anchorlab::app {

/// `anchorlab train-classifier [--scenario NAME|FILE|all]... [--variants N] [--segments DIR]...
/// [--seed S] [--out MODEL.yml] [--json FILE] [--export-segments DIR]`: trains the feature
/// classifier on labelled segments (simulated and / or a user's), evaluates it on a stratified
/// 70/30 split, prints the held-out accuracy and confusion matrix, and with --out saves it.
int trainClassifierCommand(const QStringList& arguments);

}  // namespace anchorlab::app
