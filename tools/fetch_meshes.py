#!/usr/bin/env python3
"""Fetch the real test meshes of docs/data.md into a cache outside the source tree.

The meshes come from Debian's libcgal-demo package (CC0 data), downloaded with `apt-get
download` (no installation), and are checked against the SHA-256 sums below. Meshes already in
the cache with the right sum are left alone, so a second run costs nothing. `--dragon` also
puts the Stanford dragon (res2, from the Stanford 3D Scanning Repository) into the cache, from
a local copy of `dragon_vrip_res2.ply.gz`, for the pipeline benchmark.

    tools/fetch_meshes.py [--dir DIR] [--dragon dragon_vrip_res2.ply.gz]
                                          (DIR default ~/.cache/spheremesh/meshes)
"""
import argparse
import gzip
import hashlib
import pathlib
import subprocess
import sys
import tarfile
import tempfile

PACKAGE = "libcgal-demo"
ARCHIVE_IN_PACKAGE = "usr/share/doc/libcgal-dev/data.tar.gz"
MESHES = {
    "elephant.off": "be4e1ea68f5f840a3d2ada69d828222e76a57d9e25b21e19a9deacd3f2328e02",
    "refined_elephant.off": "a170eed4ef33ef412a72b824d791f69ea59ee5f5a7c12dc1ae9077b6eb030650",
    "camel.off": "9ac960a9fee27e6fcc6baaa2340260834625084ee20f4a97194212404e650a22",
    "elk.off": "7f1229fd3de0b4fc0884bbbfbd056a57ff0cb0f7afd71b5168a84209cc585abb",
    "hand.off": "cfcf1562726167ca704a091a8651bfd1d72f6eb96b4b2819321f0520721b35c7",
    "bunny00.off": "ab651cb04955c161efaeb079035a1e5e1f0e0d1f816a2df67beaea68f393ff2b",
    "fandisk.off": "edffb263f037b023757259befd5532fccb48bdc3c35a1da2e11e235a647bd050",
    "cow.off": "1c5a25c3047fc6b14dd0c962d3562b1796671422ab4634f9d46f9f23814cd54a",
    "eight.off": "58fa129fbd64d519034b12c73ecb463ae55832710aa34fddd0504debd044f71d",
    "elephant-with-holes.off": "0262a20c433534623af10f2b8b3aeb9067792486195cac47738bc6abea0cb8d0",
    "armadillo.off": "6f7f3ca1abc506569466b72f2f59d49493a284e7376d7a7e23c08115ec8cec4e",
    # Beyond the table (tools/check_last_fit.py): scans, CAD parts, characters.
    "couplingdown.off": "01fc9017b44a803b1130f8f5d51f0c7d8bbfa27b908f5166c498fe21e57f2284",
    "bull.off": "5c7b9631f8c278c12b30c0eea0b72da871504674516daf7d7eaaf5fa4154224a",
    "dino.off": "acca16a64f425dd705375ada71ed4cf046beb2a1a06629a3c2325bb0530475db",
    "femur.off": "75d208fabf7a7b134cfcf2171bad68c331e3bff55309ffe38a01a7b31352fbc6",
    "homer.off": "99396cceb6f97e9681545d5c718d4ed87da3ceb78d22afb0218d570e9f0a0873",
    "knot1.off": "13d9d2f3459189630680dad6a3b5528d5cc794967b791580a0e1f6642903d030",
    "lion.off": "5749c7a8d89a7fbda350e842c6b5f233595ea6e6201604087219325af9c82070",
    "mushroom.off": "03768b314714676d9305361c7c124be3b2c991c59fe8c752a49047115b4dfa00",
    "ChineseDragon-10kv.off": "f633bdfaac7a0f99e0fab668c34862f0c26f341cfdb4665bab282d79b788db02",
    "bones.off": "004bd26f0029910eb2e2fd38b7ca11ea05dd4182e247c0fb778533b860dd7ab2",
    "head.off": "75aecfdbf9c0386dd839f5bf0322fb5a889ed7efd31d040f125e383041b4b919",
    "blobby.off": "ab217f67fefdf8a8e01563d09135f05ab02330064a3c0180570546887d01b7f1",
    "pig.off": "7a164eee3a5c3630687974862cb587082e25fca1e8cc99d43bd3626bb5f87ff2",
    "triceratops.off": "0fb444933884486a09eb4329a832f15ab792590f2a5bb75385d157e654ddbf5c",
    "rotor.off": "8db85ca5041eef6d952e48f0553a25fddb42f237b80a37b7aff096b8df3aca32",
    "spool.off": "84ec2367becf6994f96055fa88aaf3a00df1fdd84bd0fa615bdc043c9944b7b1",
    "man.off": "9f04482c1028de539f02319c476d6c95141e9fbc389e9d469041ab63096de5d4",
    "mannequin-devil.off": "9424b7132b58766984051fb7757543e88972f91fe7e9565d4e5b715b204f74a5",
    "bear.off": "058f6ce62635e5f86958adea9706a8dca3ebe4fae76a0d32b8318d107d40bda6",
}
# A real scan that no Debian package carries: the Stanford dragon's "res2" (Stanford 3D Scanning
# Repository), copied in from a local file with --dragon, checked and decompressed.
DRAGON = "dragon_vrip_res2.ply"
DRAGON_GZ_SHA256 = "c2ce8bd94d038d850ad23d2a5eef3e03f8333bb4023f08896f96a7b1d2e208cc"


def sha256(path):
    return hashlib.sha256(path.read_bytes()).hexdigest()


def missing(cache):
    return [name for name, digest in MESHES.items()
            if not (cache / name).is_file() or sha256(cache / name) != digest]


def download_package(workdir):
    # apt's sandbox user must be able to write the folder it downloads into.
    workdir.chmod(0o777)
    download = ["apt-get", "download", "-q", PACKAGE]
    if subprocess.run(download, cwd=workdir, stdout=subprocess.DEVNULL).returncode != 0:
        # A fresh machine may have no package lists yet.
        subprocess.run(["apt-get", "update", "-q"], check=True, stdout=subprocess.DEVNULL)
        subprocess.run(download, cwd=workdir, check=True, stdout=subprocess.DEVNULL)
    debs = sorted(workdir.glob(PACKAGE + "_*.deb"))
    if not debs:
        raise RuntimeError(f"apt-get download {PACKAGE} produced no .deb")
    return debs[-1]


def extract(deb, workdir, names, cache):
    unpacked = workdir / "unpacked"
    subprocess.run(["dpkg-deb", "-x", str(deb), str(unpacked)], check=True)
    with tarfile.open(unpacked / ARCHIVE_IN_PACKAGE) as archive:
        for name in names:
            member = archive.getmember("data/meshes/" + name)
            data = archive.extractfile(member).read()
            if hashlib.sha256(data).hexdigest() != MESHES[name]:
                raise RuntimeError(f"{name}: SHA-256 mismatch in {deb.name}")
            (cache / name).write_bytes(data)


def copy_dragon(archive, cache):
    data = archive.read_bytes()
    if hashlib.sha256(data).hexdigest() != DRAGON_GZ_SHA256:
        raise RuntimeError(f"{archive}: SHA-256 mismatch (expected the Stanford dragon res2)")
    partial = cache / (DRAGON + ".partial")
    partial.write_bytes(gzip.decompress(data))
    partial.replace(cache / DRAGON)
    print(f"decompressed {archive.name} into {cache / DRAGON}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--dir", default=str(pathlib.Path.home() / ".cache/spheremesh/meshes"))
    parser.add_argument("--dragon", help="a local dragon_vrip_res2.ply.gz to check and decompress into DIR")
    args = parser.parse_args()
    cache = pathlib.Path(args.dir)
    cache.mkdir(parents=True, exist_ok=True)
    if args.dragon:
        copy_dragon(pathlib.Path(args.dragon), cache)
    names = missing(cache)
    if not names:
        print(f"all {len(MESHES)} meshes present in {cache}")
        return 0
    with tempfile.TemporaryDirectory() as tmp:
        workdir = pathlib.Path(tmp)
        extract(download_package(workdir), workdir, names, cache)
    print(f"fetched {len(names)} meshes into {cache}")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except (subprocess.CalledProcessError, RuntimeError, KeyError, OSError) as error:
        print(f"fetch_meshes: {error}", file=sys.stderr)
        sys.exit(1)
