#pragma once
// Minimal logging interface for core (STYLE C.14). Core logs through Log(); the CLI installs a
// stderr sink, the GUI a sink that forwards to its log dock. No Qt types here.

#include <functional>
#include <string>

namespace aerotri {

enum class LogLevel { kInfo, kWarning, kError };

using LogSink = std::function<void(LogLevel, const std::string&)>;

// Installs the process-wide sink (call from main() only). nullptr restores the stderr default.
void SetLogSink(LogSink sink);

void Log(LogLevel level, const std::string& message);
inline void LogInfo(const std::string& m) {
  Log(LogLevel::kInfo, m);
}
inline void LogWarning(const std::string& m) {
  Log(LogLevel::kWarning, m);
}
inline void LogError(const std::string& m) {
  Log(LogLevel::kError, m);
}

}  // namespace aerotri
