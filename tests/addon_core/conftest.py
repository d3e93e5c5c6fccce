"""The add-on's Blender-free package `core` (addon/core/) imported on its own, without bpy."""
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "addon"))
