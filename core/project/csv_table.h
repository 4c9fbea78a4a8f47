#pragma once
// Internal to core/project: a small delimited-text reader for the importers. Not a public API.
//
// Accepts ',', ';' or tab separated files (the separator is detected from the header line; a
// header without any of them is split on whitespace), optional double quotes around fields
// (and, in whitespace-separated files, single quotes too, as OpenDroneMap writes
// odm_xyz_opk.csv; quoted fields may hold spaces), a UTF-8 byte-order mark, '#' comment lines
// and blank lines. Column names are matched
// case-insensitively against alias lists.

#include <filesystem>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include "core/util/error.h"

namespace aerotri::internal {

struct CsvRow {
  int line = 0;  // 1-based line number in the file
  std::vector<std::string> fields;
};

class CsvTable {
 public:
  // Throws InputError naming the file if it cannot be read, has no header, or a row has a
  // different number of fields than the header.
  // header_words: column names the caller knows. When given and the first non-comment line
  // has none of them but the comment line just before it has (Agisoft Metashape writes
  // "# Label,X/Longitude,..."), that comment is the header.
  static CsvTable Read(const std::filesystem::path& file,
                       const std::vector<std::string>& header_words = {});

  const std::string& file() const { return file_; }
  int header_line() const { return header_line_; }
  const std::vector<std::string>& header() const { return header_; }  // as written, trimmed
  const std::vector<CsvRow>& rows() const { return rows_; }

  // Index of the column whose name (case-insensitive) is one of the aliases, or nullopt.
  // Throws InputError if two columns match the same alias list (ambiguous).
  std::optional<int> Find(std::initializer_list<const char*> aliases) const;
  // As Find, but throws InputError "file:line: missing column for WHAT (accepted names: ...)".
  int Require(const char* what, std::initializer_list<const char*> aliases) const;

  Location Where(const CsvRow& row, int col) const;
  std::string ColumnName(int col) const { return header_[static_cast<size_t>(col)]; }
  // The field as a finite number. Throws InputError "file:line: column 'x': ..." for empty
  // fields, NaN/inf and non-numbers.
  double Number(const CsvRow& row, int col) const;
  // nullopt for an empty field, else as Number.
  std::optional<double> OptionalNumber(const CsvRow& row, int col) const;
  // The trimmed text; throws InputError when empty and `required`.
  std::string Text(const CsvRow& row, int col, bool required = true) const;

 private:
  std::string file_;
  int header_line_ = 0;
  std::vector<std::string> header_;
  std::vector<CsvRow> rows_;
};

}  // namespace aerotri::internal
