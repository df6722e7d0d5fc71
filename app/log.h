// The command line's log: spdlog to stderr, one line per message as "inhand: <message>"
// (warnings "inhand: warning: ...", debug lines "inhand: debug: ..."). `--log-level` picks the
// least severe level shown: trace, debug, info (default), warn, error, off. Results a command
// is asked for (a run's summary, "wrote FILE") go to stdout, not here.
#pragma once

#include <spdlog/spdlog.h>

#include <string>
#include <vector>

namespace inhand::app {

// the logger every part of the app writes to (created on first use, level info)
spdlog::logger& log();

// the names --log-level accepts
const std::vector<std::string>& LogLevelNames();
// sets the level by name; throws std::invalid_argument for an unknown one
void SetLogLevel(const std::string& name);

}  // namespace inhand::app
