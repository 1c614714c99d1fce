#pragma once

#include <ompl/util/Console.h>

namespace rmpd {

/** OMPL's console (OMPL_INFORM, OMPL_WARN, ...) through spdlog's default logger. Thread safe (OMPL
 * serialises its calls; spdlog's default logger is thread safe). */
class SpdlogOutputHandler : public ompl::msg::OutputHandler {
 public:
  void log(const std::string& text, ompl::msg::LogLevel level, const char* filename, int line) override;
};

/** Installs one SpdlogOutputHandler for the process (idempotent) and sets OMPL's own level filter to
 * spdlog's current default level, so that OMPL does not format messages spdlog would drop. Call
 * again after changing spdlog's level. */
void useSpdlogForOmpl();

}  // namespace rmpd
