"""The add-on's native.py finds the engine beside its package (legacy zip, build tree) or installed
from the wheel (extension), and names the Python it lacks when neither exists (a legacy zip in
an official Blender 3.x-4.0, on Python 3.10), instead of a bare ModuleNotFoundError.

    python3.11 test_native_locator.py MODULE_DIR
"""
import importlib
import pathlib
import shutil
import sys
import tempfile
import unittest

MODULE_DIR = pathlib.Path(sys.argv.pop(1))
NATIVE = pathlib.Path(__file__).resolve().parents[2] / "addon" / "native.py"


class NativeLocator(unittest.TestCase):
    def package_with(self, folder, module=None):
        package = pathlib.Path(folder) / "located_addon"
        package.mkdir()
        (package / "__init__.py").touch()
        shutil.copy(NATIVE, package)
        if module:
            shutil.copy(module, package)
        sys.path.insert(0, folder)
        self.addCleanup(sys.path.remove, folder)
        for name in [name for name in sys.modules if name.startswith("located_addon")]:
            del sys.modules[name]

    def test_finds_the_module_beside_the_package(self):
        (module,) = MODULE_DIR.glob("_spheremesh.*.so")
        with tempfile.TemporaryDirectory() as folder:
            self.package_with(folder, module)
            native = importlib.import_module("located_addon.native")
            self.assertEqual(native._spheremesh.__name__, "located_addon._spheremesh")

    def test_names_the_python_it_has_no_engine_for(self):
        with tempfile.TemporaryDirectory() as folder:
            self.package_with(folder)
            with self.assertRaisesRegex(ImportError, r"no native engine for this Blender's Python 3\.\d+"):
                importlib.import_module("located_addon.native")


if __name__ == "__main__":
    unittest.main()
