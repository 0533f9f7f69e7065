#include "checks.h"

#include <cmath>
#include <string_view>

#include "core/bytes.h"
#include "evo/detail/checkpoint.h"
#include "runs/config.h"
#include "script/script.h"
#include "sim/episode.h"

namespace adam::fuzz {

std::string check_script(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto loaded = script::load(text, "fuzz.adam");
  if (!loaded) {
    for (const auto& d : loaded.diagnostics())
      if (d.line <= 0 || d.column <= 0) return "a diagnostic without a position: " + d.format();
    return {};
  }
  const std::string canonical = script::print(loaded->document);
  const auto again = script::load(canonical, "canonical.adam");
  if (!again) return "the canonical form does not load:\n" + core::format_all(again.diagnostics()) + canonical;
  if (!robot::identical(again->robot, loaded->robot)) return "the canonical form is another robot:\n" + canonical;
  if (script::print(again->document) != canonical) return "the canonical form is not a fixed point:\n" + canonical;
  const std::string plain = script::print_robot(loaded->robot);
  const auto flat = script::load(plain, "flat.adam");
  if (!flat || !robot::identical(flat->robot, loaded->robot)) return "the part-free form is another robot:\n" + plain;
  return {};
}

std::string check_simulation(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto loaded = script::load(text, "fuzz.adam");
  if (!loaded) return {};  // check_script looks at refusals
  sim::Settings settings;
  settings.settle = 0.25;
  settings.seconds = 0.75;
  const sim::EpisodeResult r = sim::simulate(loaded->robot, settings);
  for (double v : {r.fitness, r.distance, r.seconds, r.path_length, r.mean_speed, r.max_height})
    if (!std::isfinite(v)) return "a result that is not finite, stop " + std::string(sim::stop_name(r.stop));
  if (r.stop != sim::Stop::completed) {
    if (r.reason.empty()) return "a stop without a reason";
    if (r.fitness != 0.0) return "a stopped episode with a fitness";
    return {};
  }
  const long expected = std::lround((settings.settle + settings.seconds) / settings.dt);
  if (r.steps != expected)
    return "a completed episode of " + std::to_string(r.steps) + " steps, not " + std::to_string(expected);
  if (r.fitness != r.distance) return "a completed episode whose fitness is not its distance";
  if (!r.final_com.allFinite() || !r.start_com.allFinite()) return "a centre of mass that is not finite";
  return {};
}

std::string check_config(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto config = runs::parse_config(text, "fuzz.toml");
  if (!config) {
    if (config.diagnostics().empty()) return "an error without a message";
    return {};
  }
  const std::string written = runs::write_config(*config);
  const auto back = runs::parse_config(written, "written.toml");
  if (!back) return "the written config does not read:\n" + core::format_all(back.diagnostics()) + written;
  if (runs::write_config(*back) != written) return "the written config reads as another config:\n" + written;
  return {};
}

namespace {
std::string check_checkpoint_bytes(const std::string& bytes) {
  const auto state = evo::decode_checkpoint(bytes, "fuzz.bin");
  if (!state) {
    if (state.diagnostics().empty() || state.diagnostics()[0].message.rfind("cannot resume from this checkpoint: ", 0) != 0)
      return "a refusal without its message";
    return {};
  }
  // the current version round-trips byte for byte; an older one is written anew, and that
  // must read back as the same state
  const std::string again = evo::encode_checkpoint(*state);
  const bool current = bytes.size() > 8 && static_cast<unsigned char>(bytes[8]) == evo::kCheckpointVersion;
  if (current && again != bytes) return "a decoded checkpoint encodes to other bytes";
  const auto reread = evo::decode_checkpoint(again, "again.bin");
  if (!reread || !(*reread == *state)) return "a decoded checkpoint, encoded again, reads as another state";
  return {};
}
}  // namespace

std::string check_checkpoint(const std::uint8_t* data, std::size_t size) {
  std::string bytes(reinterpret_cast<const char*>(data), size);
  if (std::string problem = check_checkpoint_bytes(bytes); !problem.empty()) return problem;
  if (bytes.size() < 8) return {};
  core::ByteWriter sum;
  sum.u64(core::fnv1a64(std::string_view(bytes).substr(0, bytes.size() - 8)));
  bytes.replace(bytes.size() - 8, 8, sum.bytes());
  return check_checkpoint_bytes(bytes);
}

}  // namespace adam::fuzz
