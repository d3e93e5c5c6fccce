#pragma once
// OpenMP threads that finish their share of a parallel region spin until the others are done.
// When anything else runs on the machine (Blender itself, a build, a browser), a spinning thread
// takes the core from the very thread it waits for, which doubled the engine's times beside one
// busy process. libgomp reads its wait policy once, when it loads, so a program that wants it
// passive sets OMP_WAIT_POLICY and starts itself anew; a policy the user set is left alone.
#include <cstdlib>

#include <unistd.h>

namespace spheremesh {

/// Call first in main(). Returns only if the policy was set already or the restart failed (the
/// program then runs with the runtime's default policy).
inline void restart_with_passive_openmp_waiting(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") != nullptr) return;
  if (setenv("OMP_WAIT_POLICY", "passive", 1) != 0) return;
  execv("/proc/self/exe", argv);
}

}  // namespace spheremesh
