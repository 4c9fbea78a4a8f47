#pragma once
// A tiny argument parser for aerotri-cli subcommands: positionals plus "--key value" options
// and "--flag" switches. Unknown options are errors that name the option and the command.

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace aerotri::cli {

class Args {
 public:
  // value_options: options that take a value; flags: options without one.
  // Throws InputError on an unknown option or a missing value.
  Args(const std::string& command, const std::vector<std::string>& argv,
       const std::set<std::string>& value_options, const std::set<std::string>& flags = {});

  const std::vector<std::string>& positional() const { return positional_; }
  std::optional<std::string> Get(const std::string& name) const;
  std::string GetOr(const std::string& name, const std::string& fallback) const;
  bool Has(const std::string& name) const;
  // Parses a numeric option; throws InputError naming the option if it is not a number.
  std::optional<double> GetDouble(const std::string& name) const;
  std::optional<long long> GetInt(const std::string& name) const;
  // Throws InputError unless exactly n positionals were given.
  void RequirePositional(size_t n, const std::string& usage) const;

 private:
  std::string command_;
  std::vector<std::string> positional_;
  std::map<std::string, std::string> values_;
  std::set<std::string> flags_;
};

}  // namespace aerotri::cli
