#include "app/log.h"

#include <spdlog/pattern_formatter.h>
#include <spdlog/sinks/stdout_sinks.h>

#include <memory>
#include <stdexcept>

namespace inhand::app {
namespace {

// "warning: " before a warning, nothing before an error or information
class LevelPrefix final : public spdlog::custom_flag_formatter {
 public:
  void format(const spdlog::details::log_msg& msg, const std::tm&,
              spdlog::memory_buf_t& dest) override {
    const char* p = "";
    switch (msg.level) {
      case spdlog::level::trace:
        p = "trace: ";
        break;
      case spdlog::level::debug:
        p = "debug: ";
        break;
      case spdlog::level::warn:
        p = "warning: ";
        break;
      default:
        break;
    }
    dest.append(p, p + std::char_traits<char>::length(p));
  }
  std::unique_ptr<custom_flag_formatter> clone() const override {
    return std::make_unique<LevelPrefix>();
  }
};

std::shared_ptr<spdlog::logger> Make() {
  auto logger =
      std::make_shared<spdlog::logger>("inhand", std::make_shared<spdlog::sinks::stderr_sink_mt>());
  auto formatter = std::make_unique<spdlog::pattern_formatter>();
  formatter->add_flag<LevelPrefix>('*').set_pattern("inhand: %*%v");
  logger->set_formatter(std::move(formatter));
  logger->set_level(spdlog::level::info);
  logger->flush_on(spdlog::level::trace);  // stderr is unbuffered for the user: keep it so
  return logger;
}

}  // namespace

spdlog::logger& log() {
  static const std::shared_ptr<spdlog::logger> logger = Make();
  return *logger;
}

const std::vector<std::string>& LogLevelNames() {
  static const std::vector<std::string> names = {"trace", "debug", "info", "warn", "error", "off"};
  return names;
}

void SetLogLevel(const std::string& name) {
  for (const auto& n : LogLevelNames())
    if (n == name) {
      log().set_level(spdlog::level::from_str(name));
      return;
    }
  throw std::invalid_argument("--log-level: unknown level '" + name + "'");
}

}  // namespace inhand::app
