#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <anchorlab/anchoring/similarity.hpp>
#include <anchorlab/learning/labelled_pair.hpp>

struct sqlite3;

namespace anchorlab::learning {

/// One labelled (percept, anchor) pair of a decision.
struct LabelRow {
  /// Identifies the decision the pair belongs to (one percept at one frame); assigned by the
  /// store when the decision is added.
  std::int64_t decision_id = 0;
  /// Who labelled it ("oracle" for the simulator's labeller, a person's name otherwise) and in
  /// which session (free text, e.g. "shell-game#3 seed 17").
  std::string annotator;
  std::string session;
  /// Stream time of the frame, seconds.
  double frame_time_s = 0.0;
  std::string percept_id;
  std::string anchor_id;
  /// The five similarities of the pair, in the order of anchoring::Feature.
  anchoring::SimilarityVector similarities{};
  /// The time window k of the decision (anchors last seen within [t − k, t] were candidates),
  /// seconds.
  double k_s = 0.0;
  /// 1: the percept is this anchor's object; 0: it is not.
  int label = 0;
  /// What kind of moment the decision was (learning/decision_kind.hpp: "reappearance",
  /// "routine", …); "unknown" for decisions of stores older than schema 2 and for people's.
  std::string kind = "unknown";
};

/// A decision: the candidates shown for one percept, each with its label (at most one 1).
struct Decision {
  std::string annotator;
  std::string session;
  double frame_time_s = 0.0;
  std::string percept_id;
  double k_s = 0.0;
  /// What kind of moment it was (see LabelRow::kind); not empty.
  std::string kind = "unknown";
  struct Candidate {
    std::string anchor_id;
    anchoring::SimilarityVector similarities{};
    int label = 0;
  };
  std::vector<Candidate> candidates;
};

/// What a person said one segment is ("this is a mug"): the class label of a percept, with
/// what the feature classifier needs to learn from it.
struct ClassLabel {
  /// Assigned by the store when the label is added.
  std::int64_t id = 0;
  /// As for decisions (LabelRow).
  std::string annotator;
  std::string session;
  double frame_time_s = 0.0;
  std::string percept_id;
  /// The class, e.g. "mug": not empty, no surrounding blanks, no comma, quote or line break
  /// (the segment-directory format must hold it).
  std::string label;
  /// The segment's 3-D box extents, metres (each ≥ 0).
  std::array<double, 3> size_m{};
  /// The segment's bounding box cut from the colour image as a PNG, RGBA, the mask as alpha
  /// (classification::encodeSegmentImage). Not empty.
  std::vector<std::uint8_t> patch_png;
  /// When it was added, UTC ISO 8601 (filled in by the store).
  std::string created;
};

/// The label store: a SQLite file (WAL journal) holding labelled pairs by decision, with a
/// schema version. One transaction per decision, so a killed process keeps every decision it
/// had added. Files of a newer schema, or that are not anchorlab label stores, are refused with
/// an InputError naming the file, and never written to. A store of an older schema is
/// migrated in place when opened, in one transaction (schema 1 → 2 adds the decisions' `kind`,
/// "unknown" for the rows it held; 2 → 3 adds the table of class labels, empty).
class LabelStore {
 public:
  /// The schema version this build writes and reads.
  static constexpr int kSchemaVersion = 3;

  /// Opens (creating when absent; an empty file or schema-less SQLite database is set up as a new
  /// store) the store at `path`. Throws InputError for a corrupt file, a SQLite file that is not
  /// a label store, a newer schema, or a file that cannot be opened.
  static LabelStore open(const std::string& path);

  LabelStore(LabelStore&&) noexcept;
  LabelStore& operator=(LabelStore&&) noexcept;
  ~LabelStore();

  /// Adds a decision in one transaction and returns its decision id. Throws
  /// std::invalid_argument for no candidates, more than one label 1, a label other than 0/1, or
  /// a non-finite similarity, frame_time_s or k_s; InputError when the write fails.
  std::int64_t addDecision(const Decision& decision);
  /// Removes a decision and its rows (undo); false when there is none with that id. Ids are
  /// never reused, so a stale id never removes a later decision.
  bool removeDecision(std::int64_t decision_id);

  /// Adds a class label in one transaction and returns its id. Throws std::invalid_argument
  /// for a label the format cannot hold, an empty patch, or a negative or non-finite size or
  /// time; InputError when the write fails.
  std::int64_t addClassLabel(const ClassLabel& label);
  /// Removes a class label (undo); false when there is none with that id. Ids are never reused.
  bool removeClassLabel(std::int64_t id);
  /// Every class label, oldest first.
  std::vector<ClassLabel> classLabels() const;
  std::size_t classLabelCount() const;

  /// Every row, in decision order then candidate order.
  std::vector<LabelRow> rows() const;
  /// The rows as training pairs.
  std::vector<LabelledPair> pairs() const;
  std::size_t decisionCount() const;
  std::size_t rowCount() const;

  /// Writes every row (match labels; class labels carry images and stay in the store) as CSV (header: decision_id,annotator,session,frame_time_s,percept_id,
  /// anchor_id,s_class,s_color,s_position,s_size,s_time,k_s,label,kind) through a temporary file.
  /// LF line ends, RFC 4180 quoting; numbers in the shortest form that reads back bit for bit,
  /// whatever the C locale. Throws InputError when it cannot write, or `csv_path` is the store.
  void exportCsv(const std::string& csv_path) const;
  /// Adds the decisions of a CSV file written by exportCsv (rows grouped by their decision_id;
  /// new ids are assigned). Files of older builds, without the last column `kind`, are read
  /// too; their decisions get kind "unknown". All or nothing: a malformed row (reported as
  /// "FILE:LINE: column: problem") adds nothing. Returns the number of decisions added.
  std::size_t importCsv(const std::string& csv_path);
  /// Adds every decision and class label of another store (new ids, creation times kept), all
  /// or nothing. Returns the count of decisions. Throws InputError when `other` is this store's file.
  std::size_t merge(const LabelStore& other);

  const std::string& path() const { return path_; }

 private:
  struct Database;
  LabelStore(std::string path, std::unique_ptr<Database> database);
  /// The open connection; throws std::logic_error after a move.
  sqlite3* handle() const;
  /// Validates and adds the decisions in one transaction (importCsv); returns their count.
  std::size_t addDecisions(const std::vector<Decision>& decisions);

  std::string path_;
  std::unique_ptr<Database> database_;
};

}  // namespace anchorlab::learning
