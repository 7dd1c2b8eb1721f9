#pragma once
/// Label-name tables: CSV files "shape,label,name" giving the name of every raw label of every
/// shape (e.g. coseg-chairs/labels.csv), used to merge inconsistent numberings into one LabelSet.
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <utility>

namespace partsynth {

struct LabelNameTable {
  std::string file;  ///< the CSV path, for messages
  /// (shape name, raw label) -> (label name, line number in the CSV)
  std::map<std::pair<std::string, int>, std::pair<std::string, long>> rows;

  /// The name of raw label `label` of shape `shape`, or nullptr when the CSV has no such row.
  const std::string* find(const std::string& shape, int label) const;
};

/// Read a label-name CSV. The first non-blank line must be the header "shape,label,name"
/// (case-insensitive, blanks around fields ignored); every other non-blank line has exactly three
/// fields (double quotes allow commas inside a field): a non-empty shape name, an integer raw
/// label in [0, 2^31) and a non-empty label name; both names must pass check_name (UTF-8, no
/// control or bidirectional-override characters). The same (shape, label) twice with different
/// names is an error, with the same name it is ignored. Throws InputError(csv, "line N", problem)
/// on any violation, InputError(csv, "", "cannot open file: ...") when unreadable.
LabelNameTable read_label_csv(const std::filesystem::path& csv);

/// read_label_csv on bytes already in memory; `file` names them in messages.
LabelNameTable parse_label_csv(std::string_view data, const std::string& file);

/// A two-column CSV mapping keys to label names (PartNet "path,label", ShapeNet-Part
/// "label,name").
struct NameMapTable {
  std::string file;                                          ///< the CSV path, for messages
  std::map<std::string, std::pair<std::string, long>> rows;  ///< key -> (name, line number)
  /// The name for `key`, or nullptr.
  const std::string* find(const std::string& key) const;
};

/// Read a CSV whose first non-blank line is the header "<key_header>,<value_header>"
/// (case-insensitive) and whose other lines are "key,name" with both fields non-empty and names
/// passing check_name; quoting as read_label_csv. The same key twice with different names is an
/// error. Throws InputError(csv, "line N", problem).
NameMapTable read_name_map_csv(const std::filesystem::path& csv, std::string_view key_header,
                               std::string_view value_header);
NameMapTable parse_name_map_csv(std::string_view data, const std::string& file,
                                std::string_view key_header, std::string_view value_header);

}  // namespace partsynth
