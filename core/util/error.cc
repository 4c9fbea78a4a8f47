#include "core/util/error.h"

namespace aerotri {

std::string Location::ToString() const {
  std::string out = file;
  if (line > 0) out += (out.empty() ? "line " : ":") + std::to_string(line);
  if (!item.empty()) out += (out.empty() ? "" : ": ") + item;
  return out;
}

static std::string Compose(const Location& where, const std::string& what) {
  const std::string prefix = where.ToString();
  return prefix.empty() ? what : prefix + ": " + what;
}

InputError::InputError(const Location& where, const std::string& what)
    : std::runtime_error(Compose(where, what)), where_(where) {}

}  // namespace aerotri
