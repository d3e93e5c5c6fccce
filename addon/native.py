"""The native engine `_spheremesh`: a file beside this package in the legacy add-on (and the
build tree), a module installed from the bundled wheel in a Blender 4.2+ extension."""
import importlib
import importlib.util
import sys

_BESIDE = f"{__package__}._spheremesh"
_INSTALLED = "_spheremesh"
_found = next((name for name in (_BESIDE, _INSTALLED) if importlib.util.find_spec(name)), None)
if _found is None:
    # A legacy zip in a Blender whose Python it was not built for (the official 3.x-4.0 embed 3.10).
    raise ImportError(
        f"Sphere Meshes has no native engine for this Blender's Python {sys.version_info.major}."
        f"{sys.version_info.minor}: install the extension zip in Blender 4.2 or later (Python 3.11 "
        f"or 3.13), or the legacy zip in a Blender on Python 3.11 (Debian 12's 3.4, the official 4.1)")
_spheremesh = importlib.import_module(_found)
