// One input of the scenario fuzzer: loaded as a scenario file from a scratch folder laid out like
// scenarios/ (so that the seeds' includes resolve). The property checked: an input either fails
// with a located ScenarioError, or it loads, builds its controller and its MJCF scene, and its
// resolved scenario loads back to the same resolved scenario. Anything else (another exception,
// a crash, a sanitizer report, a trap) is a finding.
#pragma once

#include <cstddef>
#include <cstdint>

namespace inhand::fuzz {

// 0 for a refused or a good input; aborts on a broken property. Other exceptions propagate.
int ScenarioOne(const uint8_t* data, size_t size);

}  // namespace inhand::fuzz
