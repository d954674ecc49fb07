// The label store's class labels (schema 3): what a person said a segment is.
#include "label_store_test_support.hpp"

namespace anchorlab::learning {
namespace {

using namespace test;

ClassLabel mugLabel(const std::string& label = "mug") {
  ClassLabel mug;
  mug.annotator = "Ada";
  mug.session = "desk #1";
  mug.frame_time_s = 12.5;
  mug.percept_id = "p3";
  mug.label = label;
  mug.size_m = {0.08, 0.09, 0.11};
  // Any bytes: the store keeps the patch as given; decoding is the classifier's side.
  mug.patch_png = {0x89, 'P', 'N', 'G', 0, 255, 7};
  return mug;
}

TEST_F(LabelStoreTest, ClassLabelsAreStoredWholeAndRemovedByUndo) {
  LabelStore store = LabelStore::open(path("labels.sqlite"));
  const std::int64_t first = store.addClassLabel(mugLabel());
  const std::int64_t second = store.addClassLabel(mugLabel("bottle"));
  EXPECT_LT(first, second);
  ASSERT_EQ(store.classLabelCount(), 2u);
  const std::vector<ClassLabel> labels = store.classLabels();
  EXPECT_EQ(labels[0].id, first);
  EXPECT_EQ(labels[0].annotator, "Ada");
  EXPECT_EQ(labels[0].session, "desk #1");
  EXPECT_DOUBLE_EQ(labels[0].frame_time_s, 12.5);
  EXPECT_EQ(labels[0].percept_id, "p3");
  EXPECT_EQ(labels[0].label, "mug");
  EXPECT_DOUBLE_EQ(labels[0].size_m[2], 0.11);
  EXPECT_EQ(labels[0].patch_png, mugLabel().patch_png);
  EXPECT_FALSE(labels[0].created.empty());
  EXPECT_EQ(labels[1].label, "bottle");
  // Match labels are a separate thing.
  EXPECT_EQ(store.decisionCount(), 0u);

  EXPECT_TRUE(store.removeClassLabel(first));
  EXPECT_FALSE(store.removeClassLabel(first));
  // A fresh id, never a reused one, so a stale undo cannot remove a later label.
  EXPECT_GT(store.addClassLabel(mugLabel()), second);
  EXPECT_EQ(LabelStore::open(path("labels.sqlite")).classLabelCount(), 2u);
}

TEST_F(LabelStoreTest, ClassLabelsTheFormatCannotHoldAreRefused) {
  LabelStore store = LabelStore::open(path("labels.sqlite"));
  for (const char* bad : {"", " mug", "mug ", "mug,cup", "a\"b", "two\nlines"}) {
    SCOPED_TRACE(bad);
    EXPECT_THROW(store.addClassLabel(mugLabel(bad)), std::invalid_argument);
  }
  ClassLabel no_patch = mugLabel();
  no_patch.patch_png.clear();
  EXPECT_THROW(store.addClassLabel(no_patch), std::invalid_argument);
  ClassLabel negative = mugLabel();
  negative.size_m[1] = -0.1;
  EXPECT_THROW(store.addClassLabel(negative), std::invalid_argument);
  ClassLabel no_time = mugLabel();
  no_time.frame_time_s = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(store.addClassLabel(no_time), std::invalid_argument);
  EXPECT_EQ(store.classLabelCount(), 0u);
  // A label with blanks inside is a name like any other.
  EXPECT_NO_THROW(store.addClassLabel(mugLabel("coffee mug")));
}

TEST_F(LabelStoreTest, MergeCarriesClassLabels) {
  LabelStore target = LabelStore::open(makeStore("a.sqlite", 2));
  {
    LabelStore other = LabelStore::open(makeStore("b.sqlite", 1));
    other.addClassLabel(mugLabel());
    other.addClassLabel(mugLabel("bottle"));
    EXPECT_EQ(target.merge(other), 1u);
  }
  ASSERT_EQ(target.classLabelCount(), 2u);
  EXPECT_EQ(target.classLabels()[1].label, "bottle");
  EXPECT_EQ(target.classLabels()[1].patch_png, mugLabel().patch_png);
  EXPECT_EQ(target.decisionCount(), 3u);
}

TEST_F(LabelStoreTest, SchemaTwoGainsAnEmptyClassLabelTable) {
  const std::string file = makeStore("two.sqlite", 2);
  // Back to schema 2 as an older anchorlab wrote it: no class_labels table.
  execSql(file,
          "DROP TABLE class_labels; UPDATE meta SET value = '2' WHERE key = 'schema_version';");
  {
    LabelStore store = LabelStore::open(file);
    EXPECT_EQ(store.decisionCount(), 2u);
    EXPECT_EQ(store.classLabelCount(), 0u);
    store.addClassLabel(mugLabel());
  }
  EXPECT_EQ(queryText(file, "SELECT value FROM meta WHERE key = 'schema_version'"), "3");
  EXPECT_EQ(queryText(file, "SELECT label FROM class_labels"), "mug");
}

}  // namespace
}  // namespace anchorlab::learning
