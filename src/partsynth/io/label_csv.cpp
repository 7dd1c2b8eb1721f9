#include "partsynth/io/label_csv.h"

#include <cctype>
#include <vector>

#include "partsynth/core/error.h"
#include "partsynth/core/name_check.h"
#include "partsynth/io/file_bytes.h"
#include "partsynth/io/text_scan.h"

namespace partsynth {
namespace {

/// Split one CSV line into fields; false on an unterminated quote.
bool split_csv(std::string_view line, std::vector<std::string>& fields) {
  fields.clear();
  std::string cur;
  bool quoted = false, was_quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"') {
        if (i + 1 < line.size() && line[i + 1] == '"') {
          cur += '"';
          ++i;
        } else {
          quoted = false;
        }
      } else {
        cur += c;
      }
    } else if (c == '"' && text::trim(cur).empty()) {
      quoted = true;
      was_quoted = true;
      cur.clear();
    } else if (c == ',') {
      fields.push_back(was_quoted ? cur : std::string(text::trim(cur)));
      cur.clear();
      was_quoted = false;
    } else if (!(was_quoted && text::is_blank(c))) {
      cur += c;
    }
  }
  if (quoted) return false;
  fields.push_back(was_quoted ? cur : std::string(text::trim(cur)));
  return true;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

const std::string* LabelNameTable::find(const std::string& shape, int label) const {
  auto it = rows.find({shape, label});
  return it == rows.end() ? nullptr : &it->second.first;
}

LabelNameTable read_label_csv(const std::filesystem::path& csv) {
  return parse_label_csv(read_file_bytes(csv), csv.string());
}

LabelNameTable parse_label_csv(std::string_view data, const std::string& file) {
  LabelNameTable table;
  table.file = file;
  text::LineReader lines(data);
  std::string_view line;
  std::vector<std::string> fields;
  bool have_header = false;
  while (lines.next(line)) {
    if (lines.line_no() == 1 && line.substr(0, 3) == "\xEF\xBB\xBF") line.remove_prefix(3);
    if (text::trim(line).empty()) continue;
    auto fail = [&](const std::string& problem) {
      throw InputError(table.file, "line " + std::to_string(lines.line_no()), problem);
    };
    if (!split_csv(line, fields)) fail("unterminated double quote");
    if (!have_header) {
      if (fields.size() != 3 || lower(fields[0]) != "shape" || lower(fields[1]) != "label" ||
          lower(fields[2]) != "name")
        fail("expected the header line 'shape,label,name', got " + text::quoted(text::trim(line)));
      have_header = true;
      continue;
    }
    if (fields.size() != 3)
      fail("expected 3 fields 'shape,label,name', got " + std::to_string(fields.size()));
    int label;
    if (fields[0].empty()) fail("empty shape name");
    const std::string element = "line " + std::to_string(lines.line_no());
    check_name(fields[0], table.file, element, "shape name");
    if (!text::parse_int(std::string_view(fields[1]), label) || label < 0)
      fail("label " + text::quoted(fields[1]) + " is not a non-negative integer below 2^31");
    if (fields[2].empty()) fail("empty label name");
    check_name(fields[2], table.file, element, "label name");
    auto [it, inserted] = table.rows.emplace(std::make_pair(fields[0], label),
                                             std::make_pair(fields[2], lines.line_no()));
    if (!inserted && it->second.first != fields[2])
      fail("shape '" + fields[0] + "' label " + std::to_string(label) + " is named '" + fields[2] +
           "' here but '" + it->second.first + "' at line " + std::to_string(it->second.second));
  }
  if (!have_header)
    throw InputError(table.file, "line 1",
                     "empty file (expected the header line 'shape,label,name')");
  return table;
}

const std::string* NameMapTable::find(const std::string& key) const {
  auto it = rows.find(key);
  return it == rows.end() ? nullptr : &it->second.first;
}

NameMapTable read_name_map_csv(const std::filesystem::path& csv, std::string_view key_header,
                               std::string_view value_header) {
  return parse_name_map_csv(read_file_bytes(csv), csv.string(), key_header, value_header);
}

NameMapTable parse_name_map_csv(std::string_view data, const std::string& file,
                                std::string_view key_header, std::string_view value_header) {
  NameMapTable table;
  table.file = file;
  const std::string header = std::string(key_header) + "," + std::string(value_header);
  text::LineReader lines(data);
  std::string_view line;
  std::vector<std::string> fields;
  bool have_header = false;
  while (lines.next(line)) {
    if (lines.line_no() == 1 && line.substr(0, 3) == "\xEF\xBB\xBF") line.remove_prefix(3);
    if (text::trim(line).empty()) continue;
    const std::string element = "line " + std::to_string(lines.line_no());
    auto fail = [&](const std::string& problem) { throw InputError(table.file, element, problem); };
    if (!split_csv(line, fields)) fail("unterminated double quote");
    if (!have_header) {
      if (fields.size() != 2 || lower(fields[0]) != key_header || lower(fields[1]) != value_header)
        fail("expected the header line '" + header + "', got " + text::quoted(text::trim(line)));
      have_header = true;
      continue;
    }
    if (fields.size() != 2)
      fail("expected 2 fields '" + header + "', got " + std::to_string(fields.size()));
    if (fields[0].empty()) fail("empty " + std::string(key_header));
    if (fields[1].empty()) fail("empty " + std::string(value_header));
    check_name(fields[0], table.file, element, std::string(key_header));
    check_name(fields[1], table.file, element, "label name");
    auto [it, inserted] =
        table.rows.emplace(fields[0], std::make_pair(fields[1], lines.line_no()));
    if (!inserted && it->second.first != fields[1])
      fail("'" + fields[0] + "' is named '" + fields[1] + "' here but '" + it->second.first +
           "' at line " + std::to_string(it->second.second));
  }
  if (!have_header)
    throw InputError(table.file, "line 1", "empty file (expected the header line '" + header + "')");
  return table;
}

}  // namespace partsynth
