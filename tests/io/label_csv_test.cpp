#include "partsynth/io/label_csv.h"

#include <gtest/gtest.h>

#include "io_test_util.h"

namespace partsynth {
namespace {

using testing::expect_input_error;
using testing::scratch_dir;
using testing::write_file;

TEST(LabelCsv, ReadsRowsWithQuotesAndBlanks) {
  auto p = write_file(scratch_dir(), "names.csv",
                      "\xEF\xBB\xBFShape, Label ,NAME\r\n"
                      "0,2,seat\n"
                      "\n"
                      " 0 , 3 , legs \n"
                      "chair_a,1,\"arm, left\"\n"
                      "chair_a,2,\"say \"\"hi\"\"\"\n"
                      "0,2,seat\n");
  LabelNameTable t = read_label_csv(p);
  ASSERT_NE(t.find("0", 2), nullptr);
  EXPECT_EQ(*t.find("0", 2), "seat");
  EXPECT_EQ(*t.find("0", 3), "legs");
  EXPECT_EQ(*t.find("chair_a", 1), "arm, left");
  EXPECT_EQ(*t.find("chair_a", 2), "say \"hi\"");
  EXPECT_EQ(t.find("0", 1), nullptr);
  EXPECT_EQ(t.rows.size(), 4u);
}

TEST(LabelCsv, Errors) {
  auto dir = scratch_dir();
  expect_input_error([&] { read_label_csv(write_file(dir, "nohead.csv", "0,1,back\n")); },
                     "nohead.csv", "line 1",
                     "expected the header line 'shape,label,name', got '0,1,back'");
  expect_input_error([&] { read_label_csv(write_file(dir, "empty.csv", "\n\n")); }, "empty.csv",
                     "line 1", "empty file");
  expect_input_error(
      [&] { read_label_csv(write_file(dir, "num.csv", "shape,label,name\n0,1,back\n0,x,seat\n")); },
      "num.csv", "line 3", "label 'x' is not a non-negative integer");
  expect_input_error(
      [&] { read_label_csv(write_file(dir, "neg.csv", "shape,label,name\n0,-1,back\n")); },
      "neg.csv", "line 2", "label '-1' is not a non-negative integer");
  expect_input_error(
      [&] { read_label_csv(write_file(dir, "fields.csv", "shape,label,name\n0,1\n")); },
      "fields.csv", "line 2", "expected 3 fields 'shape,label,name', got 2");
  expect_input_error(
      [&] { read_label_csv(write_file(dir, "noname.csv", "shape,label,name\n0,1, \n")); },
      "noname.csv", "line 2", "empty label name");
  expect_input_error(
      [&] { read_label_csv(write_file(dir, "quote.csv", "shape,label,name\n0,1,\"back\n")); },
      "quote.csv", "line 2", "unterminated double quote");
  expect_input_error(
      [&] {
        read_label_csv(
            write_file(dir, "dup.csv", "shape,label,name\n0,1,back\n0,2,seat\n0,1,legs\n"));
      },
      "dup.csv", "line 4", "shape '0' label 1 is named 'legs' here but 'back' at line 2");
  expect_input_error([&] { read_label_csv(dir / "none.csv"); }, "none.csv", "", "cannot open file");
}

}  // namespace
}  // namespace partsynth
