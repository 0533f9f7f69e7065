#pragma once
// Running `adam` under mpirun from a test, with the environment OpenMPI needs here.

#include <sys/wait.h>

#include <cstdlib>
#include <string>
#include <vector>

namespace adam::testing {

// mpirun as root needs the first two; --oversubscribe allows more ranks than cores, and
// idle ranks yield the processor instead of spinning on it. Under the sanitizers the
// ranks do not look for leaks: OpenMPI's own could only be told apart by their whole
// stacks (its libraries have no frame pointers for the fast unwinder), and unwinding in
// full on every malloc deadlocks inside LLVM's JIT when a rank draws (llvmpipe registers
// its code's unwind tables while it holds the unwinder's lock). The rest of the suite
// checks the same code for leaks without MPI.
inline std::vector<std::string> mpi_env() {
  std::vector<std::string> env = {"OMPI_ALLOW_RUN_AS_ROOT=1", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1",
                                  "OMPI_MCA_mca_base_component_disable_dlclose=1", "OMPI_MCA_mpi_yield_when_idle=1"};
  const char* now = std::getenv("ASAN_OPTIONS");
  env.push_back(std::string("ASAN_OPTIONS=") + (now ? std::string(now) + ":" : "") + "detect_leaks=0");
  return env;
}

// `binary` is adam, or the build of it whose evaluations fail on request
inline int run_mpirun(int ranks, const std::vector<std::string>& args, const std::string& log,
                      std::vector<std::string> env = mpi_env(), const std::string& binary = ADAM_BINARY) {
  const std::string cmd = "mpirun --oversubscribe -np " + std::to_string(ranks) + " " + binary;
  std::string line;
  for (const auto& e : env) line += e + " ";
  line += cmd;
  for (const auto& a : args) line += " " + a;
  line += " >" + log + " 2>&1";
  const int status = std::system(line.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace adam::testing
