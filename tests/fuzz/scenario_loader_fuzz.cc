// libFuzzer target of the scenario loader: any bytes are either a scenario or one
// std::invalid_argument (a YamlFileError with its position); nothing else may escape, crash, hang
// or leak. A scenario that loads must also write out and load back (the round trip). Seed corpus:
// the shipped scenarios (tests/fuzz/corpus/scenario_loader, copies of scenarios/*.yaml).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <string>

#include "hpomdp/scenario/scenario_file.h"
#include "hpomdp/scenario/scenario_writer.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::optional<hpomdp::Scenario> scenario;
  try {
    scenario.emplace(hpomdp::ParseScenario(text, "fuzz.yaml"));
  } catch (const std::invalid_argument&) {
    return 0;  // bad input, reported with its position
  }
  try {
    hpomdp::ParseScenario(hpomdp::WriteScenario(*scenario), "written.yaml");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "a loaded scenario did not load back after writing: %s\n", e.what());
    std::abort();
  }
  return 0;
}
