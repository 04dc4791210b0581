#include "placecover/core/log.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

namespace placecover::log {
namespace {
spdlog::logger& logger() {
  static auto instance = [] {
    auto l = spdlog::stderr_color_mt("placecover");
    l->set_pattern("[%l] %v");
    l->set_level(spdlog::level::warn);
    return l;
  }();
  return *instance;
}

spdlog::level::level_enum toSpd(Level level) {
  switch (level) {
    case Level::kDebug:
      return spdlog::level::debug;
    case Level::kInfo:
      return spdlog::level::info;
    case Level::kWarn:
      return spdlog::level::warn;
    case Level::kError:
      return spdlog::level::err;
    case Level::kOff:
      break;
  }
  return spdlog::level::off;
}
}  // namespace

void setLevel(Level level) { logger().set_level(toSpd(level)); }

void write(Level level, const std::string& message) { logger().log(toSpd(level), message); }

}  // namespace placecover::log
