// libFuzzer entry point (clang -fsanitize=fuzzer): see scenario_target.h
#include "tests/fuzz/scenario_target.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return inhand::fuzz::ScenarioOne(data, size);
}
