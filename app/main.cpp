// valsalva: command-line entry point (subcommands are defined in app/cli.cpp).
#include <unistd.h>

#include <cstdlib>

#include "app/cli.hpp"

namespace {

// OpenMP threads that spin at barriers collapse when another process holds a core (the descheduled
// thread keeps the others spinning for its whole time slice: 15-25x slower runs at --ncpu 2 on a
// loaded machine, README "Threads"). Passive waiting sleeps in the kernel instead. libgomp reads its
// settings in a library constructor, before main, so the setting takes effect by running the program
// again with it in the environment. A user's own OMP_WAIT_POLICY or GOMP_SPINCOUNT is kept.
void default_to_passive_waiting(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") || std::getenv("GOMP_SPINCOUNT")) return;
  if (::setenv("OMP_WAIT_POLICY", "PASSIVE", 0) != 0) return;
  ::execv("/proc/self/exe", argv);  // returns only on failure: then run with the default policy,
  ::unsetenv("OMP_WAIT_POLICY");      // and say so to what this process starts and reads back
}

}  // namespace

int main(int argc, char** argv) {
  default_to_passive_waiting(argv);
  return valsalva::app::run_cli(argc, argv);
}
