#include "app/sim_evaluator.h"

#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <string>

#include "sim/episode.h"

namespace adam::app {

namespace {

// Test-only fault injection, so that the tests can show a run surviving its workers:
// ADAM_TEST_FAULT=crash:N makes every robot of exactly N modules crash its worker
// (SIGSEGV), hang:N makes it hang. Read once, when the evaluator is made.
struct Fault {
  enum Kind { none, crash, hang } kind = none;
  std::size_t modules = 0;
};

Fault fault_from_environment() {
  const char* env = std::getenv("ADAM_TEST_FAULT");
  if (!env) return {};
  const std::string spec = env;
  const auto colon = spec.find(':');
  if (colon == std::string::npos) return {};
  const std::string what = spec.substr(0, colon);
  const auto n = std::strtoul(spec.c_str() + colon + 1, nullptr, 10);
  if (what == "crash") return {Fault::crash, n};
  if (what == "hang") return {Fault::hang, n};
  return {};
}

}  // namespace

evo::EvaluateOne sim_evaluator(const sim::Settings& settings) {
  const Fault fault = fault_from_environment();
  return [settings, fault](const robot::Robot& robot) {
    if (fault.kind != Fault::none && robot.modules.size() == fault.modules) {
      if (fault.kind == Fault::crash) {
        std::signal(SIGSEGV, SIG_DFL);  // a plain crash, even where a sanitizer handles SIGSEGV
        std::raise(SIGSEGV);
      }
      while (true) ::pause();
    }
    const sim::EpisodeResult r = sim::simulate(robot, settings);
    return evo::Evaluation{r.fitness, r.reason};
  };
}

}  // namespace adam::app
