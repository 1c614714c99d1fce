#include "common/tools/SpdlogOutputHandler.h"

#include <spdlog/spdlog.h>

namespace rmpd {

namespace {

spdlog::level::level_enum toSpdlog(ompl::msg::LogLevel level) {
  switch (level) {
    case ompl::msg::LOG_DEV2:
    case ompl::msg::LOG_DEV1:
      return spdlog::level::trace;
    case ompl::msg::LOG_DEBUG:
      return spdlog::level::debug;
    case ompl::msg::LOG_INFO:
      return spdlog::level::info;
    case ompl::msg::LOG_WARN:
      return spdlog::level::warn;
    case ompl::msg::LOG_ERROR:
      return spdlog::level::err;
    case ompl::msg::LOG_NONE:
      break;
  }
  return spdlog::level::off;
}

ompl::msg::LogLevel toOmpl(spdlog::level::level_enum level) {
  switch (level) {
    case spdlog::level::trace:
      return ompl::msg::LOG_DEV2;
    case spdlog::level::debug:
      return ompl::msg::LOG_DEBUG;
    case spdlog::level::info:
      return ompl::msg::LOG_INFO;
    case spdlog::level::warn:
      return ompl::msg::LOG_WARN;
    case spdlog::level::err:
    case spdlog::level::critical:
      return ompl::msg::LOG_ERROR;
    default:
      return ompl::msg::LOG_NONE;
  }
}

}  // namespace

void SpdlogOutputHandler::log(const std::string& text, ompl::msg::LogLevel level, const char* filename,
                              int line) {
  const auto spdLevel = toSpdlog(level);
  if (spdLevel == spdlog::level::off) return;
  // The source location is OMPL's, so that a warning says which OMPL file raised it.
  spdlog::default_logger_raw()->log(spdlog::source_loc{filename, line, ""}, spdLevel, "[ompl] {}", text);
}

void useSpdlogForOmpl() {
  // OMPL keeps a raw pointer to its handler: a function-local static outlives every use.
  static SpdlogOutputHandler handler;
  // useOutputHandler() also remembers the previous handler: installing ours twice would lose OMPL's.
  if (ompl::msg::getOutputHandler() != &handler) ompl::msg::useOutputHandler(&handler);
  ompl::msg::setLogLevel(toOmpl(spdlog::default_logger_raw()->level()));
}

}  // namespace rmpd
