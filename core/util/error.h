#pragma once
// Error types of the core library.
//
// Core code never aborts on user data (STYLE C.11). Bad input throws InputError, whose message
// names the file, line and item; the CLI maps it to exit code 1. Broken invariants throw
// InternalError (exit code 2). Cancellation throws Cancelled, which each stage turns into
// "workspace unchanged".

#include <stdexcept>
#include <string>

namespace aerotri {

// Where a problem was found. Every field is optional; empty/0 means "not applicable".
struct Location {
  std::string file;  // path as the user gave it
  int line = 0;      // 1-based line number in a text file
  std::string item;  // the offending entity: "image 'IMG_0001.tif'", "column 'x'", ...

  std::string ToString() const;  // "file:line: item" with absent parts left out
};

// Bad user input: a malformed file, an unknown CRS, a missing image, NaN, ...
class InputError : public std::runtime_error {
 public:
  InputError(const Location& where, const std::string& what);
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
  const Location& where() const { return where_; }

 private:
  Location where_;
};

// An invariant of Aerotri itself does not hold. Never caused by user data.
class InternalError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

// The user asked to stop. Thrown by Progress::ThrowIfCancelled().
class Cancelled : public std::runtime_error {
 public:
  Cancelled() : std::runtime_error("cancelled by the user") {}
};

}  // namespace aerotri
