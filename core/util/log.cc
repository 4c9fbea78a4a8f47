#include "core/util/log.h"

#include <cstdio>
#include <mutex>

namespace aerotri {
namespace {
std::mutex g_mutex;
LogSink g_sink;

const char* LevelName(LogLevel level) {
  switch (level) {
    case LogLevel::kInfo:
      return "info";
    case LogLevel::kWarning:
      return "warning";
    case LogLevel::kError:
      return "error";
  }
  return "";
}
}  // namespace

void SetLogSink(LogSink sink) {
  std::lock_guard lock(g_mutex);
  g_sink = std::move(sink);
}

void Log(LogLevel level, const std::string& message) {
  std::lock_guard lock(g_mutex);
  if (g_sink) {
    g_sink(level, message);
  } else {
    std::fprintf(stderr, "%s: %s\n", LevelName(level), message.c_str());
  }
}

}  // namespace aerotri
