// The Python module `_spheremesh`: thin conversions over the core library, nothing numerical.
#include "bindings.h"

PYBIND11_MODULE(_spheremesh, module) {
  module.doc() = "Sphere-meshes (Thiery, Guy, Boubekeur 2013): native engine";
  bind_approximation(module);
  bind_skinning(module);
  bind_geometry(module);
}
