// Hostile inputs to every reader: coordinates out of range, names that are not clean UTF-8,
// extreme ids and counts, numbers that overflow, JSON nested without end. Inputs are made here;
// the in-memory entry points (parse_*) are the ones the fuzzers drive.
#include <gtest/gtest.h>

#include <climits>
#include <string>

#include "io_test_util.h"
#include "partsynth/io/collection_reader.h"
#include "partsynth/io/label_csv.h"
#include "partsynth/io/obj_reader.h"
#include "partsynth/io/off_reader.h"
#include "partsynth/io/ply_reader.h"
#include "partsynth/io/seg_file.h"

namespace partsynth {
namespace {

using testing::expect_input_error;

const char* k_tet_faces = "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";

TEST(HostileInput, OffCoordinateBeyondRangeIsRefusedWithVertexIndex) {
  const std::string off =
      std::string("OFF\n4 4 0\n0 0 0\n1 0 0\n0 -5e303 0\n0 0 1\n") + k_tet_faces;
  expect_input_error([&] { parse_off(off, "far.off"); }, "far.off", "vertex 2",
                     "coordinate -5e+303 is outside the accepted range [-1e12, 1e12]");
  // The limit itself is accepted.
  const std::string edge =
      std::string("OFF\n4 4 0\n0 0 0\n1e12 0 0\n0 -1e12 0\n0 0 1\n") + k_tet_faces;
  EXPECT_EQ(parse_off(edge, "edge.off").shape.mesh.V(1, 0), 1e12);
}

TEST(HostileInput, ObjGroupLabelNameWithInvalidUtf8IsRefused) {
  const std::string obj =
      "v 0 0 0\nv 1 0 0\nv 0 1 0\ng part_0_se\xFF"
      "at\nf 1 2 3\n";
  expect_input_error([&] { parse_obj(obj, "bad.obj"); }, "bad.obj", "label 0",
                     "label name 'se\\xffat' byte 2 is not valid UTF-8");
}

TEST(HostileInput, ObjLabelCommentIndexDoesNotAllocateBeyondTheFile) {
  // "# partsynth-label 999999 x" in a 60-byte file: the name is ignored, not a million entries.
  const std::string obj = "# partsynth-label 999999 x\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  EXPECT_LE(parse_obj(obj, "c.obj").raw_label_names.size(), obj.size());
}

TEST(HostileInput, PlyComponentIdIntMaxIsRenumbered) {
  const std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
      "property float z\nelement face 2\nproperty list uchar int vertex_indices\n"
      "property int component\ncomment partsynth-component 0 low\nend_header\n"
      "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2 2147483647\n3 0 1 3 0\n";
  MeshFile m = parse_ply(ply, "big.ply");
  Eigen::VectorXi comps(2);
  comps << 1, 0;
  EXPECT_EQ(m.shape.components, comps);
  EXPECT_EQ(m.shape.num_components(), 2);  // was 2147483647 + 1: signed overflow
  EXPECT_EQ(m.shape.component_names, (std::vector<std::string>{"low", ""}));
}

TEST(HostileInput, PlyLabelNameWithControlCharacterIsRefused) {
  const std::string ply =
      "ply\nformat ascii 1.0\ncomment partsynth-label 0 se\x01"
      "at\nelement vertex 3\n"
      "property float x\nproperty float y\nproperty float z\nelement face 1\n"
      "property list uchar int vertex_indices\nproperty int label\nend_header\n"
      "0 0 0\n1 0 0\n0 1 0\n3 0 1 2 0\n";
  expect_input_error([&] { parse_ply(ply, "ctl.ply"); }, "ctl.ply", "label 0",
                     "control character U+0001");
}

TEST(HostileInput, CsvLabelNameWithInvalidUtf8IsRefused) {
  expect_input_error([&] { parse_label_csv("shape,label,name\n1,0,ba\xC3(k\n", "l.csv"); }, "l.csv",
                     "line 2", "label name 'ba\\xc3(k' byte 2 is not valid UTF-8");
  expect_input_error(
      [&] { parse_label_csv(std::string("shape,label,name\n1\0x,0,back\n", 28), "l.csv"); },
      "l.csv", "line 2", "shape name '1\\x00x' has the control character U+0000");
  expect_input_error(
      [&] { parse_label_csv("shape,label,name\n1," + std::string(400, '9') + ",back\n", "l.csv"); },
      "l.csv", "line 2", "is not a non-negative integer below 2^31");
}

TEST(HostileInput, SegHugeIntegerIsOutOfRange) {
  expect_input_error([&] { parse_seg("0\n" + std::string(400, '7') + "\n", "x.seg", 2); }, "x.seg",
                     "line 2", "is out of range (labels are integers below 2^31)");
  expect_input_error([&] { parse_seg("0\n1e999999\n", "x.seg", 2); }, "x.seg", "line 2",
                     "is not an integer");
  // A face count far beyond the file does not reserve memory for it.
  expect_input_error([&] { parse_seg("0\n", "x.seg", INT_MAX); }, "x.seg", "",
                     "has 1 labels but the mesh has 2147483647 faces");
}

TEST(HostileInput, ManifestNestedTooDeeplyIsRefused) {
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  expect_input_error(
      [&] {
        parse_manifest("{\"shapes\": [{\"mesh\": \"a.off\", \"x\": " + deep + "}]}", "m.json");
      },
      "m.json", "line 1", "invalid JSON: nested deeper than 64 levels");
}

TEST(HostileInput, ManifestNumberOverflowIsAnInputError) {
  expect_input_error(
      [&] {
        parse_manifest(
            "{\"labels\": [{\"name\": \"a\", \"color\": [1e999999, 0, 0]}], \"shapes\": "
            "[{\"mesh\": \"a.off\"}]}",
            "m.json");
      },
      "m.json", "", "number overflow");
  expect_input_error(
      [&] {
        parse_manifest(
            "{\"shapes\": [{\"mesh\": \"a.off\", \"n\": " + std::string(400, '1') + "}]}",
            "m.json");
      },
      "m.json", "", "number overflow");
}

TEST(HostileInput, ManifestShapeAndLabelNamesAreChecked) {
  expect_input_error(
      [&] {
        parse_manifest("{\"shapes\": [{\"mesh\": \"a.off\", \"name\": \"a\\u0000b\"}]}", "m.json");
      },
      "m.json", "shapes[0]", "shape name 'a\\x00b' has the control character U+0000");
  expect_input_error(
      [&] {
        parse_manifest("{\"labels\": [\"s\\u202Eat\"], \"shapes\": [{\"mesh\": \"a.off\"}]}",
                       "m.json");
      },
      "m.json", "labels[0]", "bidirectional formatting character U+202E");
  // The default name, the mesh file's stem, is checked too.
  expect_input_error(
      [&] { parse_manifest("{\"shapes\": [{\"mesh\": \"a\\u2066.off\"}]}", "m.json"); }, "m.json",
      "shapes[0]", "U+2066");
}

}  // namespace
}  // namespace partsynth
