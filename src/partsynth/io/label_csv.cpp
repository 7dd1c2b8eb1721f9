#include "partsynth/io/label_csv.h"

#include <cctype>
#include <functional>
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

using Fail = std::function<void(const std::string&)>;

/// The rows of a CSV with the header `header` (case-insensitive, first non-blank line; a UTF-8
/// byte order mark is skipped): `row` gets each other non-blank line's fields (exactly
/// header.size() of them), its line number and a function throwing InputError(file, "line N").
void scan_csv(std::string_view data, const std::string& file,
              const std::vector<std::string_view>& header,
              const std::function<void(const std::vector<std::string>&, long, const Fail&)>& row) {
  std::string names;
  for (std::string_view h : header) {
    if (!names.empty()) names += ',';
    names += h;
  }
  text::LineReader lines(data);
  std::string_view line;
  std::vector<std::string> fields;
  bool have_header = false;
  while (lines.next(line)) {
    if (lines.line_no() == 1 && line.substr(0, 3) == "\xEF\xBB\xBF") line.remove_prefix(3);
    if (text::trim(line).empty()) continue;
    const Fail fail = [&](const std::string& problem) {
      throw InputError(file, "line " + std::to_string(lines.line_no()), problem);
    };
    if (!split_csv(line, fields)) fail("unterminated double quote");
    if (!have_header) {
      bool ok = fields.size() == header.size();
      for (size_t k = 0; ok && k < header.size(); ++k) ok = lower(fields[k]) == header[k];
      if (!ok)
        fail("expected the header line '" + names + "', got " + text::quoted(text::trim(line)));
      have_header = true;
      continue;
    }
    if (fields.size() != header.size())
      fail("expected " + std::to_string(header.size()) + " fields '" + names + "', got " +
           std::to_string(fields.size()));
    row(fields, lines.line_no(), fail);
  }
  if (!have_header)
    throw InputError(file, "line 1", "empty file (expected the header line '" + names + "')");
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
  scan_csv(
      data, file, {"shape", "label", "name"},
      [&](const std::vector<std::string>& fields, long line_no, const Fail& fail) {
        const std::string element = "line " + std::to_string(line_no);
        int label = 0;
        if (fields[0].empty()) fail("empty shape name");
        check_name(fields[0], table.file, element, "shape name");
        if (!text::parse_int(std::string_view(fields[1]), label) || label < 0)
          fail("label " + text::quoted(fields[1]) + " is not a non-negative integer below 2^31");
        if (fields[2].empty()) fail("empty label name");
        check_name(fields[2], table.file, element, "label name");
        auto [it, inserted] = table.rows.emplace(std::make_pair(fields[0], label),
                                                 std::make_pair(fields[2], line_no));
        if (!inserted && it->second.first != fields[2])
          fail("shape '" + fields[0] + "' label " + std::to_string(label) + " is named '" +
               fields[2] + "' here but '" + it->second.first + "' at line " +
               std::to_string(it->second.second));
      });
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
  scan_csv(data, file, {key_header, value_header},
           [&](const std::vector<std::string>& fields, long line_no, const Fail& fail) {
             const std::string element = "line " + std::to_string(line_no);
             if (fields[0].empty()) fail("empty " + std::string(key_header));
             if (fields[1].empty()) fail("empty " + std::string(value_header));
             check_name(fields[0], table.file, element, std::string(key_header));
             check_name(fields[1], table.file, element, "label name");
             auto [it, inserted] =
                 table.rows.emplace(fields[0], std::make_pair(fields[1], line_no));
             if (!inserted && it->second.first != fields[1])
               fail("'" + fields[0] + "' is named '" + fields[1] + "' here but '" +
                    it->second.first + "' at line " + std::to_string(it->second.second));
           });
  return table;
}

}  // namespace partsynth
