#pragma once
// A workspace database as data, for tests that compare two workspaces or one before and after a
// failed stage (test_e2e_cancel, test_e2e_distributed): every row of the given tables in rowid
// order, each value with its type, byte count and bytes. Opens the file read-only.

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace aerotri::test {

// table -> its rows; "#rows table" -> its row count. tables empty: every table of the file.
inline std::map<std::string, std::string> DumpTables(const std::filesystem::path& db_file,
                                                     std::vector<std::string> tables = {}) {
  std::map<std::string, std::string> out;
  sqlite3* db = nullptr;
  const std::string uri = "file:" + std::filesystem::absolute(db_file).string() + "?mode=ro";
  if (sqlite3_open_v2(uri.c_str(), &db, SQLITE_OPEN_READONLY | SQLITE_OPEN_URI, nullptr) !=
      SQLITE_OK) {
    ADD_FAILURE() << "cannot open " << db_file;
    sqlite3_close(db);
    return out;
  }
  if (tables.empty()) {
    sqlite3_stmt* s = nullptr;
    sqlite3_prepare_v2(db, "SELECT name FROM sqlite_master WHERE type = 'table' ORDER BY name", -1,
                       &s, nullptr);
    while (sqlite3_step(s) == SQLITE_ROW)
      tables.emplace_back(reinterpret_cast<const char*>(sqlite3_column_text(s, 0)));
    sqlite3_finalize(s);
  }
  for (const std::string& t : tables) {
    sqlite3_stmt* s = nullptr;
    const std::string sql = "SELECT * FROM \"" + t + "\" ORDER BY rowid";
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &s, nullptr) != SQLITE_OK) {
      ADD_FAILURE() << sql << ": " << sqlite3_errmsg(db);
      continue;
    }
    std::string& rows = out[t];
    size_t count = 0;
    while (sqlite3_step(s) == SQLITE_ROW) {
      ++count;
      for (int c = 0; c < sqlite3_column_count(s); ++c) {
        const auto* p = static_cast<const char*>(sqlite3_column_blob(s, c));
        const int n = sqlite3_column_bytes(s, c);
        rows += std::to_string(sqlite3_column_type(s, c)) + ":" + std::to_string(n) + ":";
        if (p) rows.append(p, size_t(n));
        rows += '|';
      }
      rows += '\n';
    }
    out["#rows " + t] = std::to_string(count);
    sqlite3_finalize(s);
  }
  sqlite3_close(db);
  return out;
}

}  // namespace aerotri::test
