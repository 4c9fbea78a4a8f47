#include "core/project/csv_table.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <optional>

#include "core/util/strings.h"

namespace aerotri::internal {

namespace {

// Whitespace-separated fields, each optionally in double or single quotes, as OpenDroneMap
// writes them: odm_lla_rpy.csv has "dji fc6310r 5472 3648 brown 0.6666", odm_xyz_opk.csv
// 'filename' 'x' ... A doubled quote inside a quoted field is one quote. nullopt for an
// unterminated quote.
std::optional<std::vector<std::string>> SplitWhitespaceQuoted(const std::string& line) {
  std::vector<std::string> out;
  const auto space = [](char c) { return c == ' ' || c == '\t'; };
  size_t i = 0;
  while (true) {
    while (i < line.size() && space(line[i])) ++i;
    if (i >= line.size()) break;
    std::string field;
    if (line[i] == '"' || line[i] == '\'') {
      const char q = line[i++];
      bool closed = false;
      while (i < line.size()) {
        if (line[i] == q && i + 1 < line.size() && line[i + 1] == q) {
          field += q;
          i += 2;
        } else if (line[i] == q) {
          ++i;
          closed = true;
          break;
        } else {
          field += line[i++];
        }
      }
      if (!closed) return std::nullopt;
      // A quoted field ends at the closing quote; text glued to it continues the field.
      while (i < line.size() && !space(line[i])) field += line[i++];
    } else {
      while (i < line.size() && !space(line[i])) field += line[i++];
    }
    out.push_back(Trim(field));
  }
  return out;
}

// Splits one line on `sep` (0 = whitespace, with quotes as above), honouring double quotes
// ("a,b" and "" escapes). nullopt for an unterminated quote in a whitespace-separated line.
std::optional<std::vector<std::string>> SplitLine(const std::string& line, char sep) {
  if (sep == 0) return SplitWhitespaceQuoted(line);
  std::vector<std::string> out;
  std::string field;
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        field += c;
      }
    } else if (c == '"' && Trim(field).empty()) {
      field.clear();
      quoted = true;
    } else if (c == sep) {
      out.push_back(Trim(field));
      field.clear();
    } else {
      field += c;
    }
  }
  out.push_back(Trim(field));
  return out;
}

char DetectSeparator(const std::string& header) {
  for (char c : {'\t', ';', ','})
    if (header.find(c) != std::string::npos) return c;
  return 0;
}

}  // namespace

namespace {

bool HasHeaderWord(const std::vector<std::string>& fields, const std::vector<std::string>& words) {
  for (const auto& f : fields)
    for (const auto& w : words)
      if (ToLower(f) == w) return true;
  return false;
}

}  // namespace

CsvTable CsvTable::Read(const std::filesystem::path& file,
                        const std::vector<std::string>& header_words) {
  CsvTable t;
  t.file_ = file.string();
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw InputError(Location{t.file_, 0, ""},
                     std::string("cannot open file: ") + std::strerror(errno));
  std::string line, last_comment;
  int n = 0, last_comment_line = 0;
  char sep = 0;
  const auto split = [&](const std::string& text, char separator) {
    auto fields = SplitLine(text, separator);
    if (!fields)
      throw InputError(Location{t.file_, n, ""},
                       "unterminated quote (a field opened with \" or ' is not closed)");
    return *fields;
  };
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (n == 1 && StartsWith(line, "\xEF\xBB\xBF")) line.erase(0, 3);
    const std::string trimmed = Trim(line);
    if (trimmed.empty()) continue;
    if (trimmed[0] == '#') {
      if (t.header_line_ == 0) last_comment = Trim(trimmed.substr(1)), last_comment_line = n;
      continue;
    }
    if (t.header_line_ == 0) {
      sep = DetectSeparator(trimmed);
      t.header_ = split(trimmed, sep);
      t.header_line_ = n;
      if (header_words.empty() || HasHeaderWord(t.header_, header_words) || last_comment.empty())
        continue;
      const char comment_sep = DetectSeparator(last_comment);
      std::vector<std::string> commented =
          SplitLine(last_comment, comment_sep).value_or(std::vector<std::string>{});
      if (!HasHeaderWord(commented, header_words)) continue;
      // The commented header; this line is the first data row.
      sep = comment_sep;
      t.header_ = std::move(commented);
      t.header_line_ = last_comment_line;
    }
    CsvRow row{n, split(trimmed, sep)};
    if (row.fields.size() != t.header_.size())
      throw InputError(Location{t.file_, n, ""}, "expected " + std::to_string(t.header_.size()) +
                                                     " fields as in the header (line " +
                                                     std::to_string(t.header_line_) + "), got " +
                                                     std::to_string(row.fields.size()));
    t.rows_.push_back(std::move(row));
  }
  if (t.header_line_ == 0) throw InputError(Location{t.file_, 0, ""}, "empty file (no header)");
  return t;
}

std::optional<int> CsvTable::Find(std::initializer_list<const char*> aliases) const {
  std::optional<int> found;
  for (size_t i = 0; i < header_.size(); ++i) {
    const std::string name = ToLower(header_[i]);
    for (const char* a : aliases)
      if (name == a) {
        if (found)
          throw InputError(Location{file_, header_line_, "column '" + header_[i] + "'"},
                           "means the same as column '" + header_[static_cast<size_t>(*found)] +
                               "'; keep only one");
        found = static_cast<int>(i);
      }
  }
  return found;
}

int CsvTable::Require(const char* what, std::initializer_list<const char*> aliases) const {
  if (auto c = Find(aliases)) return *c;
  std::string names;
  for (const char* a : aliases) names += (names.empty() ? "" : ", ") + std::string(a);
  throw InputError(Location{file_, header_line_, ""},
                   std::string("missing column for ") + what + " (accepted names: " + names + ")");
}

Location CsvTable::Where(const CsvRow& row, int col) const {
  return Location{file_, row.line, col >= 0 ? "column '" + ColumnName(col) + "'" : ""};
}

std::optional<double> CsvTable::OptionalNumber(const CsvRow& row, int col) const {
  if (Trim(row.fields[static_cast<size_t>(col)]).empty()) return std::nullopt;
  return Number(row, col);
}

double CsvTable::Number(const CsvRow& row, int col) const {
  const std::string& f = row.fields[static_cast<size_t>(col)];
  if (Trim(f).empty()) throw InputError(Where(row, col), "empty, a number is required");
  const auto v = ParseDouble(f);
  if (!v) throw InputError(Where(row, col), "'" + f + "' is not a number");
  if (!std::isfinite(*v)) throw InputError(Where(row, col), "'" + f + "' is not a finite number");
  return *v;
}

std::string CsvTable::Text(const CsvRow& row, int col, bool required) const {
  std::string s = Trim(row.fields[static_cast<size_t>(col)]);
  if (s.empty() && required) throw InputError(Where(row, col), "empty");
  return s;
}

}  // namespace aerotri::internal
