"""Files the add-on writes: named, staged beside their target, checked, then renamed into place.

A writer (Blender's exporters) writes into a fresh hidden folder in the target's folder; only
when it finished and the file checks out are its files renamed to their final names, so a
failure leaves no partial file and nothing named like `.glb`.
"""
import contextlib
import json
import os
import shutil
import struct
import tempfile

FORMATS = {"GLTF": ".glb", "FBX": ".fbx"}
FBX_BINARY_MAGIC = b"Kaydara FBX Binary  \x00"


class OutputError(RuntimeError):
    """A written file is missing, incomplete or could not be put in place."""


def with_extension(filepath, file_format):
    """`filepath` ending in the format's extension (.glb/.gltf kept for glTF)."""
    root, extension = os.path.splitext(filepath)
    if file_format == "GLTF" and extension.lower() in (".glb", ".gltf"):
        return filepath
    return (root if extension.lower() in FORMATS.values() else filepath) + FORMATS[file_format]


def target_problem(chosen):
    """Why the file name `chosen` cannot be written to, or None: a folder is no file name (it
    would give FOLDER/.glb), and its folder must exist."""
    if os.path.isdir(chosen) or not os.path.basename(chosen):
        return f"{chosen} is a folder: choose a file name"
    folder = os.path.dirname(chosen) or "."
    if not os.path.isdir(folder):
        return f"folder {folder} does not exist"
    return None


def check_written(path):
    """Raises OutputError unless `path` is a complete file of its kind: a .glb whose header
    length is its size, a .gltf whose JSON parses and whose buffer files sit beside it, an .fbx
    with the binary FBX header; any file must be non-empty."""
    if not os.path.isfile(path) or os.path.getsize(path) == 0:
        raise OutputError(f"the exporter wrote nothing to {os.path.basename(path)}")
    extension = os.path.splitext(path)[1].lower()
    with open(path, "rb") as file:
        head = file.read(len(FBX_BINARY_MAGIC))
    if extension == ".glb":
        size = os.path.getsize(path)
        if len(head) < 12 or head[:4] != b"glTF" or struct.unpack("<I", head[8:12])[0] != size:
            raise OutputError(f"{os.path.basename(path)} is not a complete GLB file")
    elif extension == ".gltf":
        try:
            with open(path, encoding="utf-8") as file:
                document = json.load(file)
        except (ValueError, UnicodeDecodeError) as error:
            raise OutputError(f"{os.path.basename(path)} is not valid glTF JSON: {error}") from None
        folder = os.path.dirname(path)
        for buffer in document.get("buffers", []):
            uri = buffer.get("uri", "")
            if uri and not uri.startswith("data:") and not os.path.isfile(os.path.join(folder, uri)):
                raise OutputError(f"{os.path.basename(path)} refers to {uri}, which was not written")
    elif extension == ".fbx" and head != FBX_BINARY_MAGIC:
        raise OutputError(f"{os.path.basename(path)} is not a binary FBX file")


@contextlib.contextmanager
def staged(target):
    """Yields the path the writer should write `target` to, in a new hidden folder beside it.
    After the block, checks the file (check_written) and renames every file the writer made
    into target's folder, the target itself last; on any failure (the block's exception, a bad
    file, a rename) the staging folder and what it holds are deleted and the error propagates
    (OSError, or OutputError)."""
    folder = os.path.dirname(os.path.abspath(target))
    staging = tempfile.mkdtemp(prefix=".sphere_meshes-", dir=folder)
    try:
        staged_target = os.path.join(staging, os.path.basename(target))
        yield staged_target
        check_written(staged_target)
        companions = sorted(name for name in os.listdir(staging) if name != os.path.basename(target))
        for name in companions + [os.path.basename(target)]:
            os.replace(os.path.join(staging, name), os.path.join(folder, name))
    finally:
        shutil.rmtree(staging, ignore_errors=True)
