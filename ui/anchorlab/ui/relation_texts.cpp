#include <algorithm>
#include <vector>

#include <anchorlab/ui/relation_texts.hpp>

namespace anchorlab::ui {

QStringList shownRelationTexts(const anchoring::TrackBelief& belief) {
  std::vector<anchoring::RelationBelief> relations = belief.relations;
  std::stable_sort(relations.begin(), relations.end(),
                   [](const auto& a, const auto& b) { return a.probability > b.probability; });
  QStringList texts;
  QString last_probability;
  for (const anchoring::RelationBelief& relation : relations) {
    const QString probability = QString::number(relation.probability, 'f', 2);
    if (relation.probability < kMinShownRelationProbability ||
        (texts.size() >= kMaxShownRelations && probability != last_probability)) {
      break;
    }
    texts << QStringLiteral("%1 %2 %3 %4")
                 .arg(QString::fromStdString(relation.subject),
                      QString::fromStdString(relation.relation),
                      QString::fromStdString(relation.object), probability);
    last_probability = probability;
  }
  return texts;
}

}  // namespace anchorlab::ui
