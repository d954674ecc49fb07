#include "label_store_test_support.hpp"

namespace anchorlab::learning {
namespace {

using namespace test;

TEST_F(LabelStoreTest, CreatesTheSchema) {
  const std::string file = makeStore("new.sqlite", 0);
  EXPECT_EQ(queryText(file, "SELECT value FROM meta WHERE key = 'schema_version'"), "3");
  EXPECT_EQ(queryText(file, "SELECT value FROM meta WHERE key = 'application'"),
            "anchorlab-labels");
  EXPECT_EQ(queryText(file, "PRAGMA journal_mode"), "wal");
  EXPECT_EQ(queryText(file,
                      "SELECT group_concat(name, ',') FROM (SELECT name FROM "
                      "pragma_table_info('decisions') ORDER BY cid)"),
            "id,annotator,session,frame_time_s,percept_id,k_s,created,kind");
  EXPECT_EQ(queryText(file,
                      "SELECT group_concat(name, ',') FROM (SELECT name FROM "
                      "pragma_table_info('labels') ORDER BY cid)"),
            "decision_id,position,anchor_id,s_class,s_color,s_position,s_size,s_time,label");
  // Zero-length files are new databases to SQLite, and so to the store.
  writeBytes(path("empty.sqlite"), "");
  EXPECT_EQ(LabelStore::open(path("empty.sqlite")).decisionCount(), 0u);
  execSql(path("no-schema.sqlite"), "CREATE TABLE t (x); DROP TABLE t;");
  EXPECT_EQ(LabelStore::open(path("no-schema.sqlite")).decisionCount(), 0u);
  EXPECT_EQ(queryText(path("no-schema.sqlite"), "SELECT value FROM meta WHERE key = 'application'"),
            "anchorlab-labels");
}

TEST_F(LabelStoreTest, ProcessesCreatingOneStoreTogetherShareIt) {
  const std::string file = path("shared.sqlite");
  constexpr int kProcesses = 4;
  constexpr int kEach = 10;
  std::vector<pid_t> children;
  for (int p = 0; p < kProcesses; ++p) {
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      try {
        LabelStore store = LabelStore::open(file);
        for (int i = 0; i < kEach; ++i) {
          store.addDecision(numberedDecision(i));
        }
      } catch (...) {
        ::_exit(1);
      }
      ::_exit(0);
    }
    children.push_back(child);
  }
  for (const pid_t child : children) {
    int status = 0;
    ::waitpid(child, &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "status " << status;
  }
  const LabelStore store = LabelStore::open(file);
  EXPECT_EQ(store.decisionCount(), static_cast<std::size_t>(kProcesses * kEach));
}

TEST_F(LabelStoreTest, RoundTripsDecisionsInOrder) {
  LabelStore store = LabelStore::open(path("labels.sqlite"));
  std::vector<std::int64_t> ids;
  for (int i = 0; i < 6; ++i) {
    ids.push_back(store.addDecision(numberedDecision(i)));
  }
  for (std::size_t i = 1; i < ids.size(); ++i) {
    EXPECT_LT(ids[i - 1], ids[i]);
  }
  const std::vector<LabelRow> rows = store.rows();
  std::size_t at = 0;
  for (int i = 0; i < 6; ++i) {
    expectRowsOf(numberedDecision(i), rows, at, ids[static_cast<std::size_t>(i)]);
    at += numberedDecision(i).candidates.size();
  }
  EXPECT_EQ(rows.size(), at);
  EXPECT_EQ(store.rowCount(), at);
  EXPECT_EQ(store.decisionCount(), 6u);
  const std::vector<LabelledPair> pairs = store.pairs();
  ASSERT_EQ(pairs.size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(pairs[i].similarities, rows[i].similarities);
    EXPECT_EQ(pairs[i].label, rows[i].label);
  }
  const std::string created =
      queryText(store.path(), "SELECT created FROM decisions ORDER BY id LIMIT 1");
  ASSERT_EQ(created.size(), 24u) << created;  // 2024-05-01T12:00:00.000Z
  EXPECT_EQ(created[10], 'T');
  EXPECT_EQ(created.back(), 'Z');
}

TEST_F(LabelStoreTest, RemoveDecisionTakesItsRows) {
  LabelStore store = LabelStore::open(path("labels.sqlite"));
  const std::int64_t first = store.addDecision(numberedDecision(2));  // three candidates
  const std::int64_t second = store.addDecision(numberedDecision(4));
  ASSERT_EQ(store.rowCount(), 5u);
  EXPECT_TRUE(store.removeDecision(first));
  EXPECT_FALSE(store.removeDecision(first));
  EXPECT_FALSE(store.removeDecision(12345));
  EXPECT_EQ(store.decisionCount(), 1u);
  EXPECT_EQ(store.rowCount(), 2u);
  for (const LabelRow& row : store.rows()) {
    EXPECT_EQ(row.decision_id, second);
  }
  // Undo of the latest decision, then a new one: the id is not handed out again.
  EXPECT_TRUE(store.removeDecision(second));
  EXPECT_GT(store.addDecision(numberedDecision(1)), second);
}

TEST_F(LabelStoreTest, RejectsInvalidDecisions) {
  LabelStore store = LabelStore::open(path("labels.sqlite"));
  Decision none = numberedDecision(0);
  none.candidates.clear();
  EXPECT_THROW(store.addDecision(none), std::invalid_argument);
  Decision two_matches = numberedDecision(2);
  for (auto& candidate : two_matches.candidates) {
    candidate.label = 1;
  }
  EXPECT_THROW(store.addDecision(two_matches), std::invalid_argument);
  Decision bad_label = numberedDecision(1);
  bad_label.candidates[0].label = 2;
  EXPECT_THROW(store.addDecision(bad_label), std::invalid_argument);
  Decision nan = numberedDecision(1);
  nan.candidates[1].similarities[3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(store.addDecision(nan), std::invalid_argument);
  Decision infinite = numberedDecision(1);
  infinite.candidates[0].similarities[0] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(store.addDecision(infinite), std::invalid_argument);
  Decision bad_time = numberedDecision(1);
  bad_time.frame_time_s = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(store.addDecision(bad_time), std::invalid_argument);
  EXPECT_EQ(store.decisionCount(), 0u);
  EXPECT_EQ(store.rowCount(), 0u);
}

TEST_F(LabelStoreTest, ReopeningKeepsEverything) {
  const std::string file = makeStore("labels.sqlite", 7);
  std::vector<LabelRow> before;
  {
    const LabelStore store = LabelStore::open(file);
    before = store.rows();
    EXPECT_EQ(store.decisionCount(), 7u);
  }
  LabelStore store = LabelStore::open(file);
  expectSameRows(before, store.rows());
  EXPECT_EQ(store.rows().back().decision_id, before.back().decision_id);
  EXPECT_GT(store.addDecision(numberedDecision(7)), before.back().decision_id);
  EXPECT_EQ(store.decisionCount(), 8u);
}

TEST_F(LabelStoreTest, CsvRoundTripIsExact) {
  LabelStore store = LabelStore::open(path("labels.sqlite"));
  std::mt19937_64 random(20190501);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double awkward[] = {0.1, 1.0 / 3.0, 5e-324, 2.2250738585072014e-308, 1e300, -0.0, 0.0, 1};
  for (int i = 0; i < 40; ++i) {
    Decision decision = numberedDecision(i);
    decision.frame_time_s = unit(random) * 1e4;
    decision.k_s = i < 8 ? awkward[i] : unit(random);
    for (auto& candidate : decision.candidates) {
      for (double& similarity : candidate.similarities) {
        similarity = unit(random);
      }
    }
    decision.candidates[0].similarities[0] = awkward[static_cast<std::size_t>(i) % 8];
    store.addDecision(decision);
  }
  store.exportCsv(path("labels.csv"));
  const std::string csv = readBytes(path("labels.csv"));
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "decision_id,annotator,session,frame_time_s,percept_id,anchor_id,s_class,s_color,"
            "s_position,s_size,s_time,k_s,label,kind");
  LabelStore copy = LabelStore::open(path("copy.sqlite"));
  EXPECT_EQ(copy.importCsv(path("labels.csv")), 40u);
  EXPECT_EQ(copy.decisionCount(), 40u);
  expectSameRows(store.rows(), copy.rows());
  // Exporting the copy gives the same text, but for the ids, which are the same here too.
  copy.exportCsv(path("copy.csv"));
  EXPECT_EQ(readBytes(path("copy.csv")), csv);
  // Never over the store itself.
  EXPECT_NE(errorOf([&] { store.exportCsv(store.path()); }).find("is the label store itself"),
            std::string::npos);
}

TEST_F(LabelStoreTest, CsvKeepsTrickyText) {
  LabelStore store = LabelStore::open(path("labels.sqlite"));
  const std::vector<std::string> sessions = {"shell-game#3, seed 17",
                                             "she said \"hi\"",
                                             "two\nlines",
                                             "crlf\r\nend",
                                             " spaced ",
                                             "",
                                             "\"",
                                             ",",
                                             "ünïcödé ✓",
                                             "trailing\n"};
  for (std::size_t i = 0; i < sessions.size(); ++i) {
    Decision decision = numberedDecision(static_cast<int>(i));
    decision.session = sessions[i];
    decision.annotator = "O'Brien, \"Pat\"";
    decision.candidates[0].anchor_id = "a,\"0\"\n";
    store.addDecision(decision);
  }
  store.exportCsv(path("labels.csv"));
  const std::string csv = readBytes(path("labels.csv"));
  EXPECT_NE(csv.find(",\"shell-game#3, seed 17\","), std::string::npos);
  EXPECT_NE(csv.find(",\"she said \"\"hi\"\"\","), std::string::npos);
  EXPECT_NE(csv.find(",\"two\nlines\","), std::string::npos);
  LabelStore copy = LabelStore::open(path("copy.sqlite"));
  EXPECT_EQ(copy.importCsv(path("labels.csv")), sessions.size());
  expectSameRows(store.rows(), copy.rows());
  // The same file written with CRLF record ends (as Windows tools do) and a byte order mark.
  std::string crlf = "\xEF\xBB\xBF";
  bool quoted = false;
  for (const char c : csv) {
    quoted = c == '"' ? !quoted : quoted;
    crlf += !quoted && c == '\n' ? std::string("\r\n") : std::string(1, c);
  }
  writeBytes(path("crlf.csv"), crlf);
  LabelStore from_crlf = LabelStore::open(path("crlf.sqlite"));
  EXPECT_EQ(from_crlf.importCsv(path("crlf.csv")), sessions.size());
  expectSameRows(store.rows(), from_crlf.rows());
}

TEST_F(LabelStoreTest, MalformedCsvIsReportedAndAddsNothing) {
  // The CSV of older builds (no kind column), which is still read.
  const std::string header =
      "decision_id,annotator,session,frame_time_s,percept_id,anchor_id,s_class,s_color,"
      "s_position,s_size,s_time,k_s,label\n";
  const std::string new_header = header.substr(0, header.size() - 1) + ",kind";
  const std::string good1 = "7,oracle,s,1.5,p1,a1,1,0.5,0.25,0.75,0.125,2,1\n";
  const std::string good2 = "7,oracle,s,1.5,p1,a2,0,0.5,0.25,0.75,0.125,2,0\n";
  const std::string file = path("bad.csv");
  struct Case {
    std::string text;
    std::string message;  // after "FILE:"
  };
  const std::vector<Case> cases = {
      {"", "1: empty file; expected the header " + new_header},
      {"decision_id,annotator\n" + good1,
       "1: header: expected '" + new_header +
           "' (or, from older builds, without ',kind'), found 'decision_id,annotator'"},
      {new_header + "\n" + good1, "2: expected 14 fields, found 13"},
      {new_header + "\n7,oracle,s,1.5,p1,a1,1,0.5,0.25,0.75,0.125,2,1,\n",
       "2: column kind: empty; 'unknown' when the kind is not known"},
      {new_header + "\n7,oracle,s,1.5,p1,a1,1,0.5,0.25,0.75,0.125,2,1,twins\n" +
           "7,oracle,s,1.5,p1,a2,0,0.5,0.25,0.75,0.125,2,0,routine\n",
       "3: column kind: differs from line 2 of decision 7"},
      {header + good1 + "7,oracle,s,1.5,p1,a2,0,0.5\n", "3: expected 13 fields, found 8"},
      {header + good1 + "7,oracle,s,1.5,p1,a2,0,half,0.25,0.75,0.125,2,0\n",
       "3: column s_color: 'half' is not a finite number"},
      {header + "x7,oracle,s,1.5,p1,a1,1,0.5,0.25,0.75,0.125,2,1\n",
       "2: column decision_id: 'x7' is not an integer"},
      {header + good1 + "7,oracle,s,1.5,p1,a2,0,0.5,0.25,0.75,0.125,2,2\n",
       "3: column label: '2' is neither 0 nor 1"},
      {header + good1 + "7,oracle,s,1.5,p1,a2,nan,0.5,0.25,0.75,0.125,2,0\n",
       "3: column s_class: 'nan' is not a finite number"},
      {header + good1 + "7,oracle,s,1.5,p1,a2,0,0.5,0.25,0.75,0.125,,0\n",
       "3: column k_s: '' is not a finite number"},
      {header + good1 + "7,oracle,s,1.5,p1,a2,1,0.5,0.25,0.75,0.125,2,1\n",
       "3: column label: decision 7 already has a candidate labelled 1 (line 2)"},
      {header + good1 + "7,oracle,other,1.5,p1,a2,0,0.5,0.25,0.75,0.125,2,0\n",
       "3: column session: differs from line 2 of decision 7"},
      {header + good1 + "8,oracle,\"never\nclosed,1.5,p1,a2,0,0.5,0.25,0.75,0.125,2,0\n",
       "3: column session: unterminated quoted field"},
      {header + good1 + "8,oracle,\"ab\"c,1.5,p1,a2,0,0.5,0.25,0.75,0.125,2,0\n",
       "3: column session: text after the closing quote"},
      {header + "8,oracle,\"two\nlines\",1.5,p1,a2,0,0.5,0.25,0.75,0.125,x,0\n",
       "3: column k_s: 'x' is not a finite number"},
  };
  LabelStore store = LabelStore::open(path("labels.sqlite"));
  store.addDecision(numberedDecision(1));
  const std::vector<LabelRow> before = store.rows();
  for (const Case& c : cases) {
    writeBytes(file, c.text);
    EXPECT_EQ(errorOf([&] { store.importCsv(file); }), file + ":" + c.message);
    EXPECT_EQ(store.decisionCount(), 1u);
  }
  expectSameRows(before, store.rows());
  EXPECT_EQ(errorOf([&] { store.importCsv(path("missing.csv")); }).rfind(path("missing.csv"), 0),
            0u);
  // The good rows alone form one decision of two candidates; an old file's kind is unknown.
  writeBytes(file, header + good1 + "\n" + good2);
  EXPECT_EQ(store.importCsv(file), 1u);
  EXPECT_EQ(store.rowCount(), before.size() + 2);
  EXPECT_EQ(store.rows().back().kind, "unknown");
}

TEST_F(LabelStoreTest, CsvWithAndWithoutTheKindColumn) {
  const std::string old_header =
      "decision_id,annotator,session,frame_time_s,percept_id,anchor_id,s_class,s_color,"
      "s_position,s_size,s_time,k_s,label";
  writeBytes(path("old.csv"), old_header + "\n3,oracle,s,1.5,p1,a1,1,0.5,0.25,0.75,0.125,2,1\n" +
                                  "3,oracle,s,1.5,p1,a2,0,0.5,0.25,0.75,0.125,2,0\n");
  writeBytes(path("new.csv"),
             old_header + ",kind\n4,oracle,s,2.5,p1,a1,1,0.5,0.25,0.75,0.125,2,1,twins\n" +
                 "4,oracle,s,2.5,p1,a2,0,0.5,0.25,0.75,0.125,2,0,twins\n" +
                 "5,oracle,s,2.5,p2,a2,0,0.5,0.25,0.75,0.125,2,0,\"merge-split\"\n");
  LabelStore store = LabelStore::open(path("labels.sqlite"));
  EXPECT_EQ(store.importCsv(path("old.csv")), 1u);
  EXPECT_EQ(store.importCsv(path("new.csv")), 2u);
  const std::vector<LabelRow> rows = store.rows();
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[0].kind, "unknown");
  EXPECT_EQ(rows[1].kind, "unknown");
  EXPECT_EQ(rows[2].kind, "twins");
  EXPECT_EQ(rows[3].kind, "twins");
  EXPECT_EQ(rows[4].kind, "merge-split");
  // Exported again, every row carries its kind.
  store.exportCsv(path("again.csv"));
  const std::string again = readBytes(path("again.csv"));
  EXPECT_NE(again.find(",0.125,2,1,unknown\n"), std::string::npos) << again;
  EXPECT_NE(again.find(",0.125,2,0,merge-split\n"), std::string::npos) << again;
}

// A store as anchorlab schema 1 wrote it, made with the plain sqlite3 API.
void makeSchemaOneStore(const std::string& file) {
  execSql(file, R"sql(
PRAGMA journal_mode = WAL;
CREATE TABLE meta (key TEXT PRIMARY KEY NOT NULL, value TEXT NOT NULL);
CREATE TABLE decisions (id INTEGER PRIMARY KEY AUTOINCREMENT, annotator TEXT NOT NULL,
  session TEXT NOT NULL, frame_time_s REAL NOT NULL, percept_id TEXT NOT NULL, k_s REAL NOT NULL,
  created TEXT NOT NULL);
CREATE TABLE labels (decision_id INTEGER NOT NULL REFERENCES decisions (id) ON DELETE CASCADE,
  position INTEGER NOT NULL, anchor_id TEXT NOT NULL, s_class REAL NOT NULL,
  s_color REAL NOT NULL, s_position REAL NOT NULL, s_size REAL NOT NULL, s_time REAL NOT NULL,
  label INTEGER NOT NULL CHECK (label IN (0, 1)), PRIMARY KEY (decision_id, position));
CREATE UNIQUE INDEX labels_one_match ON labels (decision_id) WHERE label = 1;
INSERT INTO meta VALUES ('schema_version', '1'), ('application', 'anchorlab-labels');
INSERT INTO decisions VALUES (1, 'oracle', 's1', 0.5, 'p0', 10, '2026-01-01T00:00:00.000Z'),
  (2, 'Ada', 's1', 1.5, 'p3', 2, '2026-01-01T00:00:01.000Z');
INSERT INTO labels VALUES (1, 0, 'cup-1', 0.9, 0.8, 0.7, 0.6, 0.5, 1),
  (1, 1, 'cup-2', 0.4, 0.3, 0.2, 0.1, 0.5, 0), (2, 0, 'cup-2', 0.25, 0.5, 0.75, 1, 0.125, 0);
)sql");
}

TEST_F(LabelStoreTest, SchemaOneIsMigratedInPlaceKeepingItsRows) {
  const std::string file = path("old.sqlite");
  makeSchemaOneStore(file);
  {
    LabelStore store = LabelStore::open(file);
    const std::vector<LabelRow> rows = store.rows();
    ASSERT_EQ(rows.size(), 3u);
    EXPECT_EQ(rows[0].anchor_id, "cup-1");
    EXPECT_EQ(rows[0].label, 1);
    EXPECT_DOUBLE_EQ(rows[0].similarities[2], 0.7);
    EXPECT_EQ(rows[2].annotator, "Ada");
    EXPECT_DOUBLE_EQ(rows[2].similarities[4], 0.125);
    for (const LabelRow& row : rows) {
      EXPECT_EQ(row.kind, "unknown");
    }
    // New decisions carry their kind next to the old ones; ids go on from the old ones.
    Decision decision = numberedDecision(0);
    decision.kind = "twins";
    EXPECT_EQ(store.addDecision(decision), 3);
    EXPECT_EQ(store.rows().back().kind, "twins");
  }
  EXPECT_EQ(queryText(file, "SELECT value FROM meta WHERE key = 'schema_version'"), "3");
  EXPECT_EQ(queryText(file, "SELECT group_concat(kind, ',') FROM decisions"),
            "unknown,unknown,twins");
  EXPECT_EQ(queryText(file, "SELECT created FROM decisions WHERE id = 2"),
            "2026-01-01T00:00:01.000Z");
  // Opening the migrated store again changes nothing.
  EXPECT_EQ(LabelStore::open(file).decisionCount(), 3u);
  EXPECT_EQ(queryText(file, "SELECT value FROM meta WHERE key = 'schema_version'"), "3");
}

TEST_F(LabelStoreTest, AFailedMigrationLeavesTheOldSchema) {
  const std::string file = path("old.sqlite");
  makeSchemaOneStore(file);
  // A column of that name already there makes the ALTER fail inside the transaction.
  execSql(file, "CREATE TABLE kind_probe (x); ALTER TABLE decisions ADD COLUMN kind TEXT;");
  const std::string message = errorOf([&] { LabelStore::open(file); });
  EXPECT_EQ(message.rfind(file + ": cannot set up the label store (", 0), 0u) << message;
  EXPECT_EQ(queryText(file, "SELECT value FROM meta WHERE key = 'schema_version'"), "1");
  EXPECT_EQ(queryText(file, "SELECT count(*) FROM labels"), "3");
}

TEST_F(LabelStoreTest, MergeAddsTheOtherStore) {
  LabelStore target = LabelStore::open(makeStore("a.sqlite", 2));
  const LabelStore source = LabelStore::open(makeStore("b.sqlite", 5));
  const std::vector<LabelRow> target_before = target.rows();
  const std::vector<LabelRow> source_rows = source.rows();
  EXPECT_EQ(target.merge(source), 5u);
  EXPECT_EQ(target.decisionCount(), 7u);
  std::vector<LabelRow> expected = target_before;
  expected.insert(expected.end(), source_rows.begin(), source_rows.end());
  expectSameRows(expected, target.rows());
  EXPECT_GT(target.rows().back().decision_id, target_before.back().decision_id);
  EXPECT_EQ(source.decisionCount(), 5u);
  EXPECT_EQ(queryText(target.path(), "SELECT created FROM decisions ORDER BY id DESC LIMIT 1"),
            queryText(source.path(), "SELECT created FROM decisions ORDER BY id DESC LIMIT 1"));
  EXPECT_EQ(errorOf([&] { target.merge(target); }),
            target.path() + ": cannot merge a label store into itself");
  const LabelStore same_file = LabelStore::open(target.path());
  EXPECT_THROW(target.merge(same_file), InputError);
  EXPECT_EQ(target.decisionCount(), 7u);
}

TEST_F(LabelStoreTest, CorruptFilesAreRefusedAndLeftAlone) {
  std::mt19937 random(7);
  std::string garbage(8192, '\0');
  for (char& c : garbage) {
    c = static_cast<char>(random());
  }
  const std::string real = readBytes(makeStore("real.sqlite", 300));
  ASSERT_GT(real.size(), 3 * 4096u);
  std::string damaged = real;  // one page in the middle overwritten
  const std::size_t middle_page = real.size() / 4096 / 2;
  damaged.replace(middle_page * 4096, 4096, std::string(4096, '\x55'));
  const std::vector<std::pair<std::string, std::string>> files = {
      {"garbage.sqlite", garbage},
      {"text.sqlite", "decision_id,annotator\n1,oracle\n"},
      {"head.sqlite", real.substr(0, 60)},
      {"first-page.sqlite", real.substr(0, 4096 + 100)},
      {"half.sqlite", real.substr(0, real.size() / 2)},
      {"damaged.sqlite", damaged},
  };
  for (const auto& [name, bytes] : files) {
    SCOPED_TRACE(name);
    writeBytes(path(name), bytes);
    const std::string message = errorOf([&] { LabelStore::open(path(name)); });
    EXPECT_EQ(message.rfind(path(name) + ": not a SQLite database (", 0), 0u) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    EXPECT_EQ(readBytes(path(name)), bytes);
  }
}

TEST_F(LabelStoreTest, NewerSchemaIsRefusedAndLeftAlone) {
  const std::string file = makeStore("newer.sqlite", 3);
  execSql(file, "UPDATE meta SET value = '4' WHERE key = 'schema_version'");
  const std::string bytes = readBytes(file);
  EXPECT_EQ(errorOf([&] { LabelStore::open(file); }),
            file + ": label store schema 4 is newer than this anchorlab (3); nothing was changed");
  EXPECT_EQ(readBytes(file), bytes);
}

TEST_F(LabelStoreTest, ForeignDatabasesAreRefusedAndLeftAlone) {
  execSql(path("people.sqlite"),
          "CREATE TABLE people (name TEXT); INSERT INTO people VALUES ('Ada');");
  execSql(path("other-meta.sqlite"),
          "CREATE TABLE meta (key TEXT, value TEXT); INSERT INTO meta VALUES ('application', "
          "'someone-else'), ('schema_version', '1');");
  execSql(path("odd-meta.sqlite"), "CREATE TABLE meta (a INTEGER); INSERT INTO meta VALUES (1);");
  for (const char* name : {"people.sqlite", "other-meta.sqlite", "odd-meta.sqlite"}) {
    SCOPED_TRACE(name);
    const std::string bytes = readBytes(path(name));
    EXPECT_EQ(errorOf([&] { LabelStore::open(path(name)); }),
              path(name) + ": not an anchorlab label store");
    EXPECT_EQ(readBytes(path(name)), bytes);
  }
  EXPECT_THROW(LabelStore::open(path("no/such/dir/labels.sqlite")), InputError);
  EXPECT_THROW(LabelStore::open(dir_.string()), InputError);
}

}  // namespace
}  // namespace anchorlab::learning
