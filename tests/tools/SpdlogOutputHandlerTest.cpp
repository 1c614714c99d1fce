#include <gtest/gtest.h>
#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/spdlog.h>

#include <sstream>

#include "common/tools/SpdlogOutputHandler.h"

namespace {

TEST(SpdlogOutputHandler, OmplMessagesReachSpdlogAtTheirLevel) {
  std::ostringstream captured;
  auto previous = spdlog::default_logger();
  auto logger =
      std::make_shared<spdlog::logger>("test", std::make_shared<spdlog::sinks::ostream_sink_mt>(captured));
  logger->set_pattern("%l %v");
  logger->set_level(spdlog::level::info);
  spdlog::set_default_logger(logger);

  rmpd::useSpdlogForOmpl();
  rmpd::useSpdlogForOmpl();  // idempotent
  OMPL_INFORM("planner %s ready", "rmpd");
  OMPL_WARN("range %d too small", 3);
  OMPL_DEBUG("not shown at info");
  EXPECT_NE(captured.str().find("info [ompl] planner rmpd ready"), std::string::npos) << captured.str();
  EXPECT_NE(captured.str().find("warning [ompl] range 3 too small"), std::string::npos) << captured.str();
  EXPECT_EQ(captured.str().find("not shown"), std::string::npos) << captured.str();

  // OMPL's own filter follows spdlog's level when installed again.
  logger->set_level(spdlog::level::err);
  rmpd::useSpdlogForOmpl();
  EXPECT_EQ(ompl::msg::getLogLevel(), ompl::msg::LOG_ERROR);
  OMPL_WARN("dropped");
  EXPECT_EQ(captured.str().find("dropped"), std::string::npos);

  // OMPL keeps our handler, which logs to whatever spdlog's default logger is: the previous one again.
  spdlog::set_default_logger(previous);
  ompl::msg::setLogLevel(ompl::msg::LOG_INFO);
}

}  // namespace
