#pragma once
// Parsing JSON files that users write (project.json, truth.json, settings files), with errors
// that name the file, the line and column, and the item.
//
// nlohmann::json::parse throws parse_error (with a byte offset) for bad syntax, but
// out_of_range 406 ("number overflow parsing '1e400'") carries no position at all, and neither
// says which item was being read. On either, ParseJsonText parses the text once more with a SAX
// handler that follows the path ("images[2].gps.z", as the project reader names items) and
// gets nlohmann's position of the failure, and throws InputError
//   "project.json:14: images[2].gps.z: number 1e400 is out of range (a double holds at most
//    ±1.8e308; ...), column 12"
//   "project.json:3: not valid JSON: syntax error ... at column 46 (in images[2].gps)".
// Header-only: core/project and core/pipeline include it (both link nlohmann_json).

#include <algorithm>
#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/util/error.h"

namespace aerotri::json_text {

namespace detail {

// Follows the path of the value being read; stops at the first error and keeps its position.
class Locator : public nlohmann::json_sax<nlohmann::json> {
 public:
  using json = nlohmann::json;

  bool null() override { return Value(); }
  bool boolean(bool) override { return Value(); }
  bool number_integer(json::number_integer_t) override { return Value(); }
  bool number_unsigned(json::number_unsigned_t) override { return Value(); }
  bool number_float(json::number_float_t, const json::string_t&) override { return Value(); }
  bool string(json::string_t&) override { return Value(); }
  bool binary(json::binary_t&) override { return Value(); }
  bool start_object(std::size_t) override {
    stack_.push_back({false, 0, {}});
    return true;
  }
  bool key(json::string_t& k) override {
    stack_.back().key = k;
    stack_.back().has_key = true;
    return true;
  }
  bool end_object() override {
    stack_.pop_back();
    return Value();
  }
  bool start_array(std::size_t) override {
    stack_.push_back({true, 0, {}});
    return true;
  }
  bool end_array() override {
    stack_.pop_back();
    return Value();
  }
  bool parse_error(std::size_t position, const std::string& last_token,
                   const nlohmann::detail::exception& ex) override {
    failed = true;
    byte = position;
    token = last_token;
    id = ex.id;
    message = ex.what();
    path = Path();
    return false;
  }

  bool failed = false;
  std::size_t byte = 0;  // nlohmann's chars_read_total at the failure: one past it
  std::string token, message, path;
  int id = 0;

 private:
  struct Frame {
    bool array;
    std::size_t count;  // elements read so far (arrays)
    std::string key;    // key of the member being read (objects)
    bool has_key = false;
  };
  bool Value() {
    if (stack_.empty()) return true;
    if (stack_.back().array)
      ++stack_.back().count;
    else
      stack_.back().has_key = false;  // the member is read; an error now is between members
    return true;
  }
  std::string Path() const {
    std::string s;
    for (const Frame& f : stack_) {
      if (f.array)
        s += "[" + std::to_string(f.count) + "]";
      else if (f.has_key)
        s += (s.empty() ? "" : ".") + f.key;
    }
    return s;
  }
  std::vector<Frame> stack_;
};

// nlohmann's message without its "[json.exception.parse_error.101] parse error at line 3,
// column 5: " prefix (the line is given by the Location).
inline std::string Reason(const std::string& what) {
  std::string s = what;
  if (s.rfind("[json.exception.", 0) == 0)
    if (const size_t end = s.find("] "); end != std::string::npos) s.erase(0, end + 2);
  if (const size_t colon = s.find(": "); s.rfind("parse error", 0) == 0 && colon != s.npos)
    s.erase(0, colon + 2);
  return s;
}

}  // namespace detail

// Parses `text` (the content of `file`). Throws InputError at file:line, naming the item (the
// path of the value being read) and the column, for bad syntax and for numbers a double
// cannot hold.
inline nlohmann::json ParseJsonText(const std::string& text, const std::string& file) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& first) {
    detail::Locator locator;
    try {
      nlohmann::json::sax_parse(text, &locator);
    } catch (const nlohmann::json::exception&) {
      // The SAX parser reports through parse_error; anything thrown is reported below.
    }
    std::size_t byte = locator.failed ? locator.byte : 0;
    if (byte > 0) --byte;  // chars_read_total counts the character that failed
    // A number is reported after it has been read: point at its start.
    if (locator.failed && locator.id == 406 && byte + 1 >= locator.token.size())
      byte = byte + 1 - locator.token.size();
    byte = std::min(byte, text.size());
    int line = 1;
    std::size_t line_start = 0;
    for (std::size_t i = 0; i < byte; ++i)
      if (text[i] == '\n') ++line, line_start = i + 1;
    const std::string column = "column " + std::to_string(byte - line_start + 1);
    const int at_line = locator.failed ? line : 0;
    if (locator.failed && locator.id == 406)
      throw InputError(Location{file, at_line, locator.path},
                       "number " + locator.token +
                           " is out of range (a double holds at most ±1.8e308; write a plausible "
                           "value or null), " +
                           column);
    throw InputError(
        Location{file, at_line, ""},
        "not valid JSON: " + detail::Reason(locator.failed ? locator.message : first.what()) +
            " at " + column + (locator.path.empty() ? "" : " (in " + locator.path + ")"));
  }
}

}  // namespace aerotri::json_text
