#pragma once
/// Splitting a shape into parts for the writers, and the part-naming convention the writers and
/// readers share (see docs/FORMATS.md).
#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "partsynth/core/label_set.h"
#include "partsynth/core/shape.h"

namespace partsynth {

/// A part: the maximal set of faces of one component that carry one label.
struct ShapePart {
  int component = 0;
  int label = -1;          ///< index into the LabelSet, -1 = unlabeled
  std::vector<int> faces;  ///< ascending face indices
};

/// Check that `shape` can be written with `labels`: V is #V by 3 and finite, F is #F by 3 with
/// #F > 0 and indices in [0, #V), labels and components are empty or have #F entries, every label
/// is -1 or a valid index into `labels`, every component is >= 0.
/// Throws UsageError("cannot write shape 'NAME': ...") otherwise.
void check_writable(const Shape& shape, const LabelSet& labels);

/// The parts of `shape`, in order of their first face. Empty labels mean all faces unlabeled,
/// empty components mean one component 0. Precondition: check_writable passed.
std::vector<ShapePart> shape_parts(const Shape& shape);

/// The faces of `parts` concatenated (the order writers emit them), and whether that differs
/// from 0, 1, 2, ... (then writers record it so readers can restore the original order).
std::vector<int> written_face_order(const std::vector<ShapePart>& parts, bool& reordered);

/// Undo a writer's part-grouped face order: face i of `shape` goes back to position order[i]
/// (F rows, labels and components move together). Returns false and leaves `shape` unchanged
/// when `order` is not a permutation of 0..#F-1.
bool restore_face_order(Shape& shape, const std::vector<int>& order);

/// Label of face f (-1 when the shape has no labels); component of face f (0 when none).
int face_label(const Shape& shape, int f);
int face_component(const Shape& shape, int f);

/// Name of label `label` in `labels`, "unlabeled" for -1.
std::string label_display_name(const LabelSet& labels, int label);

/// Colour of label `label` in `labels`: its stored colour, the palette's when the set has none
/// for it, grey (palette_color(-1)) for -1.
Color label_color(const LabelSet& labels, int label);

/// A colour in [0,1] as the byte triple 0..255 (rounded, clamped) written to PLY, OFF and MTL.
std::array<int, 3> color_bytes(const Color& c);

/// `name` with blanks and line breaks replaced by '_' (one token, for OBJ/MTL material names).
std::string token_name(std::string_view name);

/// The writers' part name "part_<index>_<label name>" (blanks in the label name become '_').
std::string part_name(int index, std::string_view label_name);

/// Inverse of part_name: true when `name` is "part_<digits>_<rest>" with a non-empty rest.
bool parse_part_name(std::string_view name, int& index, std::string& label_name);

/// `s` with line breaks replaced by blanks (for one-line header comments).
std::string single_line(std::string_view s);

}  // namespace partsynth
