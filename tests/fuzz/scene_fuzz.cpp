// libFuzzer harness: the scene parser — any text as a scene file goes through
// coupler::read_run_settings (TOML, every [run] / [coupling] / [transport] key with its bounds,
// the participant sections) and ends in settings or a SceneError naming the key.
#include <cstddef>
#include <cstdint>
#include <string>

#include "hydrofrac/coupler/run_settings.hpp"
#include "hydrofrac/messages/scene_table.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const hydrofrac::coupler::RunSettings s = hydrofrac::coupler::read_run_settings(text, "fuzz.toml");
    // The participant sections are handed on as TOML text: it must parse again.
    for (const auto& p : s.participants) (void)hydrofrac::protocol::SceneTable::parse(p.section_toml, "section");
  } catch (const hydrofrac::protocol::SceneError&) {
  }
  return 0;
}
