// consumer DB: writes a tetrahedron into a new collection database through the installed
// library, reads it back and prints "SHAPE FACES LABEL".
#include <cstdio>

#include "partsynth/store/database.h"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  partsynth::Database db = partsynth::Database::create_or_open(argv[1]);
  partsynth::LabelSet labels;
  labels.add("body");
  db.put_labels(labels);
  partsynth::Shape s;
  s.name = "tet";
  s.mesh.V.resize(4, 3);
  s.mesh.V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
  s.mesh.F.resize(4, 3);
  s.mesh.F << 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3;
  s.labels = Eigen::VectorXi::Zero(4);
  s.components = Eigen::VectorXi::Zero(4);
  db.put_shape(s);
  const partsynth::Shape back = db.load_shape("tet");
  std::printf("%s %d %s\n", back.name.c_str(), back.num_faces(), db.labels().names.at(0).c_str());
  return 0;
}
