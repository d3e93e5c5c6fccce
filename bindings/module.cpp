// The Python module `_spheremesh`: thin conversions over the core library, nothing numerical.
#include <cstdlib>

#include "bindings.h"

PYBIND11_MODULE(_spheremesh, module) {
  // OpenMP threads that spin while waiting take the core from the thread they wait for when
  // anything else runs, and in Blender something always does (native/cli/passive_waiting.h).
  // The wheels' runtime (LLVM's, linked in) reads the policy when the engine first uses it, so
  // setting it here is in time; a policy the user set is kept. (GCC's libgomp, in a module built
  // against it, has read it already when it loaded, and keeps spinning.)
  setenv("OMP_WAIT_POLICY", "passive", 0);
  module.doc() = "Sphere-meshes (Thiery, Guy, Boubekeur 2013): native engine";
  bind_approximation(module);
  bind_skinning(module);
  bind_geometry(module);
}
