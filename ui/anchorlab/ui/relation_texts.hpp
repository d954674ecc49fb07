#pragma once

#include <QStringList>

#include <anchorlab/anchoring/anchor.hpp>

namespace anchorlab::ui {

/// Relations below this probability are noise, not belief worth showing.
inline constexpr double kMinShownRelationProbability = 0.05;
/// At most this many relations are shown per anchor, ties with the last one shown included.
inline constexpr int kMaxShownRelations = 3;

/// The relations of `belief` worth showing, most probable first, as "block-1 under cup-2 0.91":
/// those at least 5 % probable, the three most probable, and every further one that shows the
/// same probability (two decimals) as the third, so that equally likely relations are never
/// cut arbitrarily.
QStringList shownRelationTexts(const anchoring::TrackBelief& belief);

}  // namespace anchorlab::ui
