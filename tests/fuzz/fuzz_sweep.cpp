// Fuzz target: sweep YAML text through the strict loader (engine/sweep), then the sweep's
// overrides (`set`, and the first value of every `grid` axis) applied to a fixed scenario, as
// the first task of the sweep would apply them. Paths in the sweep are relative to the shipped
// sweeps/ folder, so that the shipped sweeps' `scenarios: [../scenarios/*.yaml]` match files.
#include <cstdint>
#include <string>
#include <vector>

#include "engine/scenario/scenario_io.hpp"
#include "engine/sweep/sweep_spec.hpp"
#include "tests/fuzz/fuzz_support.hpp"

namespace {

const char* const kScenario =
    "name: fuzz\n"
    "world: ../worlds/room/room.glb\n"
    "teach:\n"
    "  waypoints: [[0, 0], [3, 0], [4, 1]]\n"
    "repeat:\n"
    "  walkers: [{waypoints: [[5, 1], [5, -1]]}]\n"
    "  faults: [{type: blackout, start_s: 1, duration_s: 1}]\n"
    "lights: [{type: spot, position: [1, 1, 2.5]}]\n";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace minav::engine;
  const std::string text(minav::fuzz::as_text(data, size));
  minav::fuzz::load_or_refuse([&] {
    const std::filesystem::path base = MINAV_SOURCE_DIR "/sweeps";
    const SweepSpec spec = parse_sweep(text, "fuzz.yaml", base);
    std::vector<ScenarioOverride> overrides;
    for (const SweepOverride& o : spec.set)
      overrides.push_back({o.path, o.value, o.where, base});
    for (const SweepAxis& axis : spec.grid)
      overrides.push_back({axis.path, axis.values.front().value, axis.values.front().where, base});
    (void)parse_scenario(kScenario, "scenario.yaml", base, overrides);
  });
  return 0;
}
