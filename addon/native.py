"""The native engine `_spheremesh`: a file beside this package in the legacy add-on (and the
build tree), a module installed from the bundled wheel in a Blender 4.2+ extension."""
import importlib
import importlib.util

_BESIDE = f"{__package__}._spheremesh"
_spheremesh = importlib.import_module(_BESIDE if importlib.util.find_spec(_BESIDE) else "_spheremesh")
