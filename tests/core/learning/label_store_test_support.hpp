#pragma once

// Helpers shared by the label store tests.
#include <csignal>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <anchorlab/common/error.hpp>
#include <anchorlab/learning/label_store.hpp>

namespace anchorlab::learning::test {

namespace fs = std::filesystem;

inline std::string readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline void writeBytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// Runs literal SQL on a file with the plain sqlite3 API, as another tool would.
inline void execSql(const std::string& path, const char* sql) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr),
            SQLITE_OK);
  char* message = nullptr;
  const int rc = sqlite3_exec(db, sql, nullptr, nullptr, &message);
  EXPECT_EQ(rc, SQLITE_OK) << (message != nullptr ? message : "");
  sqlite3_free(message);
  sqlite3_close(db);
}

// The first column of the first row of a query, as text ("" when there is none).
inline std::string queryText(const std::string& path, const char* sql) {
  sqlite3* db = nullptr;
  std::string result;
  if (sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK) {
    sqlite3_stmt* statement = nullptr;
    if (sqlite3_prepare_v2(db, sql, -1, &statement, nullptr) == SQLITE_OK &&
        sqlite3_step(statement) == SQLITE_ROW && sqlite3_column_text(statement, 0) != nullptr) {
      result = reinterpret_cast<const char*>(sqlite3_column_text(statement, 0));
    }
    sqlite3_finalize(statement);
  }
  sqlite3_close(db);
  return result;
}

inline bool sameBits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

// A decision whose every field follows from `i`, so a reader can check it without a copy.
inline Decision numberedDecision(int i) {
  Decision decision;
  decision.annotator = i % 2 == 0 ? "oracle" : "Ada";
  decision.session = "session " + std::to_string(i / 10);
  decision.frame_time_s = 0.1 * i;
  decision.percept_id = "p" + std::to_string(i);
  decision.k_s = 1.0 / (i + 3);
  const char* const kinds[] = {"reappearance", "routine", "unknown", "merge-split"};
  decision.kind = kinds[i % 4];
  const int candidates = 1 + i % 3;
  for (int c = 0; c < candidates; ++c) {
    Decision::Candidate candidate;
    candidate.anchor_id = "a" + std::to_string(c);
    for (std::size_t f = 0; f < candidate.similarities.size(); ++f) {
      candidate.similarities[f] = 1.0 / (1.0 + i + c + 0.37 * static_cast<double>(f));
    }
    candidate.label = c == i % candidates ? 1 : 0;
    decision.candidates.push_back(candidate);
  }
  return decision;
}

// The rows `decision` must give, in order.
inline void expectRowsOf(const Decision& decision, const std::vector<LabelRow>& rows,
                         std::size_t first, std::int64_t id) {
  ASSERT_LE(first + decision.candidates.size(), rows.size());
  for (std::size_t c = 0; c < decision.candidates.size(); ++c) {
    const LabelRow& row = rows[first + c];
    const Decision::Candidate& candidate = decision.candidates[c];
    if (id != 0) {
      EXPECT_EQ(row.decision_id, id);
    }
    EXPECT_EQ(row.annotator, decision.annotator);
    EXPECT_EQ(row.session, decision.session);
    EXPECT_TRUE(sameBits(row.frame_time_s, decision.frame_time_s));
    EXPECT_EQ(row.percept_id, decision.percept_id);
    EXPECT_TRUE(sameBits(row.k_s, decision.k_s));
    EXPECT_EQ(row.anchor_id, candidate.anchor_id);
    for (std::size_t f = 0; f < candidate.similarities.size(); ++f) {
      EXPECT_TRUE(sameBits(row.similarities[f], candidate.similarities[f])) << "feature " << f;
    }
    EXPECT_EQ(row.label, candidate.label);
    EXPECT_EQ(row.kind, decision.kind);
  }
}

// Field by field, doubles bit for bit; decision ids only need the same grouping.
inline void expectSameRows(const std::vector<LabelRow>& a, const std::vector<LabelRow>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    SCOPED_TRACE("row " + std::to_string(i));
    EXPECT_EQ(a[i].annotator, b[i].annotator);
    EXPECT_EQ(a[i].session, b[i].session);
    EXPECT_TRUE(sameBits(a[i].frame_time_s, b[i].frame_time_s));
    EXPECT_EQ(a[i].percept_id, b[i].percept_id);
    EXPECT_EQ(a[i].anchor_id, b[i].anchor_id);
    for (std::size_t f = 0; f < a[i].similarities.size(); ++f) {
      EXPECT_TRUE(sameBits(a[i].similarities[f], b[i].similarities[f]))
          << a[i].similarities[f] << " vs " << b[i].similarities[f];
    }
    EXPECT_TRUE(sameBits(a[i].k_s, b[i].k_s));
    EXPECT_EQ(a[i].label, b[i].label);
    EXPECT_EQ(a[i].kind, b[i].kind);
    if (i > 0) {
      EXPECT_EQ(a[i].decision_id == a[i - 1].decision_id, b[i].decision_id == b[i - 1].decision_id);
    }
  }
}

template <typename Function>
inline std::string errorOf(Function function) {
  try {
    function();
  } catch (const InputError& error) {
    return error.what();
  }
  return "(no InputError)";
}

// The store holds exactly numberedDecision(0 .. count-1), in order.
inline void expectNumberedDecisions(const LabelStore& store, std::size_t count) {
  const std::vector<LabelRow> rows = store.rows();
  std::size_t at = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const Decision decision = numberedDecision(static_cast<int>(i));
    expectRowsOf(decision, rows, at, 0);
    at += decision.candidates.size();
  }
  EXPECT_EQ(rows.size(), at);
}

class LabelStoreTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("anchorlab_label_store_" + std::to_string(static_cast<long>(::getpid())) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  // A closed store holding numberedDecision(0 .. count-1).
  std::string makeStore(const std::string& name, int count) const {
    LabelStore store = LabelStore::open(path(name));
    for (int i = 0; i < count; ++i) {
      store.addDecision(numberedDecision(i));
    }
    return store.path();
  }

  fs::path dir_;
};

}  // namespace anchorlab::learning::test
