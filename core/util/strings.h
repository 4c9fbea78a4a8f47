#pragma once
// Small string helpers shared by the importers and the CLI.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace aerotri {

std::string Trim(std::string_view s);
std::string ToLower(std::string_view s);
// Splits on any of the delimiter characters; keeps empty fields.
std::vector<std::string> Split(std::string_view s, std::string_view delimiters);
// Splits on runs of whitespace; drops empty fields.
std::vector<std::string> SplitWhitespace(std::string_view s);
bool StartsWith(std::string_view s, std::string_view prefix);

// Strict parse of a whole field as a finite double ("nan", "inf", "", "1.2x" -> nullopt).
std::optional<double> ParseFiniteDouble(std::string_view s);
// Like ParseFiniteDouble but also accepts nan/inf so callers can name the problem.
std::optional<double> ParseDouble(std::string_view s);
std::optional<long long> ParseInt(std::string_view s);

}  // namespace aerotri
