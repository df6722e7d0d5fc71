// One YAML document of a scenario, checked before anyone reads it. yaml-cpp accepts much that a
// scenario must not be: an empty file, a second document, duplicate keys (the first or the last
// wins, silently), keys that are lists or mappings, a quote that is never closed (it swallows the
// rest of the file), and aliases that expand exponentially. ParseDocument refuses all of these
// with "origin:line: key.path: what", and bounds the work: at most kMaxBytes of text and
// kMaxNodes nodes with every alias expanded.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

namespace inhand::scenario {

struct DocumentLimits {
  static constexpr size_t kMaxBytes = 1 << 20;  // a scenario file, 1 MiB
  static constexpr long kMaxNodes = 100000;     // nodes, aliases expanded
};

// `text` from `origin` (a file name, or "--set key=value" for an override's value) as a node.
// `need_mapping`: the document must be a non-empty mapping of keys (a scenario file); otherwise
// any one value. Throws ScenarioError.
YAML::Node ParseDocument(const std::string& text, const std::string& origin, bool need_mapping);

}  // namespace inhand::scenario
