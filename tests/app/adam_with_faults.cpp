// `adam` whose evaluations can be made to fail, for the tests that show a run surviving
// its workers and ranks: ADAM_TEST_FAULT=crash:N makes every robot of exactly N modules
// crash the process that evaluates it (SIGSEGV), hang:N makes it hang for ever.
// crash-after:K and hang-after:K do so at the K-th evaluation of each process instead,
// whatever the robot, so that when a fault strikes does not hang on which robots a seed
// happens to make. Without the variable it is `adam`.

#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>

#include "app/commands.h"
#include "runs/sim_evaluator.h"

namespace {

struct Fault {
  enum Kind { none, crash, hang } kind = none;
  std::size_t modules = 0;      ///< robots of this many modules fail, if not 0
  std::size_t evaluation = 0;   ///< this evaluation of the process fails (from 1), if not 0
};

Fault fault_from_environment() {
  const char* env = std::getenv("ADAM_TEST_FAULT");
  if (!env) return {};
  const std::string spec = env;
  const auto colon = spec.find(':');
  if (colon == std::string::npos) return {};
  const std::string what = spec.substr(0, colon);
  const auto n = std::strtoul(spec.c_str() + colon + 1, nullptr, 10);
  if (what == "crash") return {Fault::crash, n, 0};
  if (what == "hang") return {Fault::hang, n, 0};
  if (what == "crash-after") return {Fault::crash, 0, n};
  if (what == "hang-after") return {Fault::hang, 0, n};
  return {};
}

adam::evo::EvaluateOne faulty(const adam::sim::Settings& settings, int robust_evaluations) {
  const Fault fault = fault_from_environment();
  const adam::evo::EvaluateOne real = adam::runs::sim_evaluator(settings, robust_evaluations);
  auto evaluations = std::make_shared<std::size_t>(0);
  return [fault, real, evaluations](const adam::robot::Robot& robot) {
    ++*evaluations;
    const bool strikes = (fault.modules != 0 && robot.modules.size() == fault.modules) ||
                         (fault.evaluation != 0 && *evaluations == fault.evaluation);
    if (fault.kind != Fault::none && strikes) {
      if (fault.kind == Fault::crash) {
        std::signal(SIGSEGV, SIG_DFL);  // a plain crash, even where a sanitizer handles SIGSEGV
        std::raise(SIGSEGV);
      }
      while (true) ::pause();
    }
    return real(robot);
  };
}

}  // namespace

int main(int argc, char** argv) { return adam::app::run_cli(argc, argv, std::cout, std::cerr, &faulty); }
