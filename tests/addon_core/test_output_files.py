import json
import os
import struct

import pytest

from core.output_files import OutputError, check_written, staged, target_problem, with_extension


def write_glb(path, size=64):
    with open(path, "wb") as file:
        file.write(b"glTF" + struct.pack("<II", 2, size) + bytes(size - 12))


def test_extensions():
    assert with_extension("/a/rig", "GLTF") == "/a/rig.glb"
    assert with_extension("/a/rig.gltf", "GLTF") == "/a/rig.gltf"
    assert with_extension("/a/rig.glb", "FBX") == "/a/rig.fbx"
    assert with_extension("/a/rig.v2", "FBX") == "/a/rig.v2.fbx"


def test_target_problems(tmp_path):
    assert target_problem(str(tmp_path)) == f"{tmp_path} is a folder: choose a file name"
    assert target_problem(str(tmp_path) + "/") == f"{tmp_path}/ is a folder: choose a file name"
    assert target_problem(str(tmp_path / "missing" / "a.glb")) == f"folder {tmp_path / 'missing'} does not exist"
    assert target_problem(str(tmp_path / "a.glb")) is None


def test_a_complete_file_is_renamed_into_place_with_its_companions(tmp_path):
    target = tmp_path / "rig.gltf"
    with staged(str(target)) as path:
        assert os.path.dirname(path) != str(tmp_path)  # written elsewhere first
        (tmp_path / os.path.dirname(path) / "rig.bin").write_bytes(b"\0" * 8)
        with open(path, "w") as file:
            json.dump({"buffers": [{"uri": "rig.bin", "byteLength": 8}]}, file)
    assert sorted(os.listdir(tmp_path)) == ["rig.bin", "rig.gltf"]


def test_a_failing_writer_leaves_nothing(tmp_path):
    with pytest.raises(RuntimeError, match="exporter failed"):
        with staged(str(tmp_path / "rig.glb")) as path:
            write_glb(path)
            raise RuntimeError("exporter failed")
    assert os.listdir(tmp_path) == []


@pytest.mark.parametrize("name, content, message", [
    ("rig.glb", None, "the exporter wrote nothing to rig.glb"),
    ("rig.glb", b"glTF" + struct.pack("<II", 2, 999) + bytes(20), "rig.glb is not a complete GLB file"),
    ("rig.fbx", b"; FBX 7.4.0 project file", "rig.fbx is not a binary FBX file"),
    ("rig.gltf", b'{"buffers": [{"uri": "rig.bin"}]}', "rig.gltf refers to rig.bin, which was not written"),
    ("rig.gltf", b'{"buffers": [', "rig.gltf is not valid glTF JSON"),
])
def test_an_incomplete_file_is_refused_and_removed(tmp_path, name, content, message):
    with pytest.raises(OutputError, match=message.replace(".", r"\.")):
        with staged(str(tmp_path / name)) as path:
            if content is not None:
                with open(path, "wb") as file:
                    file.write(content)
    assert os.listdir(tmp_path) == []


def test_a_failed_rename_leaves_only_what_was_there(tmp_path):
    (tmp_path / "rig.glb").mkdir()  # a folder where the file should go
    with pytest.raises(IsADirectoryError):
        with staged(str(tmp_path / "rig.glb")) as path:
            write_glb(path)
    assert os.listdir(tmp_path) == ["rig.glb"] and os.listdir(tmp_path / "rig.glb") == []


def test_an_unwritable_folder_is_an_error_before_anything_is_written():
    # procfs takes no new files, even from root.
    with pytest.raises(FileNotFoundError):
        with staged("/proc/rig.glb"):
            raise AssertionError("the writer must not run")


def test_check_written_accepts_a_complete_glb(tmp_path):
    write_glb(tmp_path / "ok.glb")
    check_written(str(tmp_path / "ok.glb"))
