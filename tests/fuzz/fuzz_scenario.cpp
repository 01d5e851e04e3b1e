// Fuzz target: scenario YAML text through the strict loader (engine/scenario), with --set
// overrides. Lines "#set key.path=value" (comments to YAML) become overrides, in order, so that
// the fuzzer varies the command-line path too.
//
// A scenario that loads must read back the same from its resolved YAML (resolved_scenario_yaml
// promises it); a difference is a finding as well.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "engine/scenario/scenario_io.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace minav::engine;
  const std::string_view text = minav::fuzz::as_text(data, size);
  minav::fuzz::load_or_refuse([&] {
    std::vector<ScenarioOverride> overrides;
    constexpr std::string_view kSet = "#set ";
    for (std::size_t at = 0; at < text.size();) {
      std::size_t end = text.find('\n', at);
      if (end == std::string_view::npos)
        end = text.size();
      const std::string_view line = text.substr(at, end - at);
      if (line.starts_with(kSet)) {
        ScenarioOverride o = parse_override(line.substr(kSet.size()));
        o.base_dir = "/fuzz/overrides";
        overrides.push_back(std::move(o));
      }
      at = end + 1;
    }
    const Scenario scenario = parse_scenario(text, "fuzz.yaml", "/fuzz/scenarios", overrides);
    const std::string resolved = resolved_scenario_yaml(scenario);
    if (parse_scenario(resolved, "resolved.yaml", "/elsewhere") != scenario) {
      std::fprintf(stderr, "the resolved scenario does not read back the same:\n%s\n",
                   resolved.c_str());
      std::abort();
    }
  });
  return 0;
}
