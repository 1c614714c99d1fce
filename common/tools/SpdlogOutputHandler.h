#pragma once

#include <ompl/util/Console.h>

namespace rmpd {

/** OMPL's console (OMPL_INFORM, OMPL_WARN, ...) through spdlog's default logger. */
class SpdlogOutputHandler : public ompl::msg::OutputHandler {
 public:
  void log(const std::string& text, ompl::msg::LogLevel level, const char* filename, int line) override;
};

/** Installs one SpdlogOutputHandler for the process (idempotent). */
void useSpdlogForOmpl();

}  // namespace rmpd
