#include "app/cli/args.h"

#include "core/util/error.h"
#include "core/util/strings.h"

namespace aerotri::cli {

Args::Args(const std::string& command, const std::vector<std::string>& argv,
           const std::set<std::string>& value_options, const std::set<std::string>& flags)
    : command_(command) {
  for (size_t i = 0; i < argv.size(); ++i) {
    const std::string& a = argv[i];
    // "-12.5" is a number, not an option.
    if (a.size() > 2 && StartsWith(a, "--")) {
      std::string name = a.substr(2), value;
      const size_t eq = name.find('=');
      bool inline_value = false;
      if (eq != std::string::npos) {
        value = name.substr(eq + 1);
        name = name.substr(0, eq);
        inline_value = true;
      }
      if (value_options.count(name)) {
        if (!inline_value) {
          if (i + 1 >= argv.size())
            throw InputError("aerotri-cli " + command_ + ": option --" + name + " needs a value");
          value = argv[++i];
        }
        values_[name] = value;
      } else if (flags.count(name) && !inline_value) {
        flags_.insert(name);
      } else {
        throw InputError("aerotri-cli " + command_ + ": unknown option --" + name);
      }
    } else {
      positional_.push_back(a);
    }
  }
}

std::optional<std::string> Args::Get(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::string Args::GetOr(const std::string& name, const std::string& fallback) const {
  return Get(name).value_or(fallback);
}

bool Args::Has(const std::string& name) const {
  return flags_.count(name) || values_.count(name);
}

std::optional<double> Args::GetDouble(const std::string& name) const {
  auto v = Get(name);
  if (!v) return std::nullopt;
  auto d = ParseFiniteDouble(*v);
  if (!d)
    throw InputError("aerotri-cli " + command_ + ": option --" + name + " expects a number, got '" +
                     *v + "'");
  return d;
}

std::optional<long long> Args::GetInt(const std::string& name) const {
  auto v = Get(name);
  if (!v) return std::nullopt;
  auto d = ParseInt(*v);
  if (!d)
    throw InputError("aerotri-cli " + command_ + ": option --" + name +
                     " expects an integer, got '" + *v + "'");
  return d;
}

void Args::RequirePositional(size_t n, const std::string& usage) const {
  if (positional_.size() != n)
    throw InputError("aerotri-cli " + command_ + ": expected " + std::to_string(n) +
                     " argument(s), got " + std::to_string(positional_.size()) +
                     "\nusage: aerotri-cli " + usage);
}

}  // namespace aerotri::cli
