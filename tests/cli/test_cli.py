#!/usr/bin/env python3
"""The command-line contract (docs/interfaces.md): outputs, exit codes and one-line errors.

    test_cli.py SPHEREMESH_BINARY SOURCE_DIR
"""
import json
import os
import pathlib
import subprocess
import sys
import tempfile
import unittest

BINARY = sys.argv.pop(1)
SOURCE = pathlib.Path(sys.argv.pop(1))
ELEPHANT = str(SOURCE / "data" / "elephant.off")


def run(*args, env=None):
    return subprocess.run([BINARY, *args], capture_output=True, text=True, timeout=300, env=env)


class Approximate(unittest.TestCase):
    def test_writes_the_requested_sphere_mesh_as_json(self):
        result = run("approximate", ELEPHANT, "--spheres", "45")
        self.assertEqual(result.returncode, 0, result.stderr)
        document = json.loads(result.stdout)
        self.assertEqual(document["format"], "spheremesh")
        self.assertEqual(document["version"], 1)
        self.assertEqual(len(document["spheres"]), 45)
        for sphere in document["spheres"]:
            self.assertEqual(len(sphere), 4)
            self.assertGreaterEqual(sphere[3], 0.0)
        for simplex in document["edges"] + document["triangles"]:
            self.assertTrue(all(0 <= i < 45 for i in simplex))

    def test_a_failed_write_is_an_error_and_leaves_no_file(self):
        # A full disk, a folder, a missing folder: each a one-line error and a non-zero exit,
        # with no partial file left behind.
        with tempfile.TemporaryDirectory() as folder:
            for target, words in (("/dev/full", "disk full"), (folder, "is a folder"),
                                  (str(pathlib.Path(folder) / "missing" / "e.json"), "cannot open")):
                result = run("approximate", ELEPHANT, "--spheres", "5", "-o", target)
                self.assertEqual(result.returncode, 1, target)
                lines = result.stderr.strip().splitlines()
                self.assertEqual(len(lines), 1, result.stderr)
                self.assertTrue(lines[0].startswith(f"spheremesh: {target}: "), lines[0])
                self.assertIn(words, lines[0])
            self.assertEqual(list(pathlib.Path(folder).iterdir()), [])
        with open("/dev/full", "w") as full:
            result = subprocess.run([BINARY, "approximate", ELEPHANT, "--spheres", "5"], stdout=full,
                                    stderr=subprocess.PIPE, text=True, timeout=300)
        self.assertEqual(result.returncode, 1)
        self.assertIn("standard output: cannot write", result.stderr)

    def test_records_the_options_it_ran_with(self):
        result = run("approximate", ELEPHANT, "--spheres", "12", "--sigma", "0.25", "--enrich", "0.01",
                     "--refine", "3", "--peak-weight", "7.5")
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertEqual(json.loads(result.stdout)["parameters"],
                         {"spheres": 12, "sigma": 0.25, "enrich": 0.01, "refine": 3, "peak_weight": 7.5})

    def test_output_file_and_stats(self):
        with tempfile.TemporaryDirectory() as folder:
            out = pathlib.Path(folder) / "e.json"
            result = run("approximate", ELEPHANT, "--spheres", "20", "--sigma", "0",
                         "--enrich", "0.01", "-o", str(out), "--stats")
            self.assertEqual(result.returncode, 0, result.stderr)
            self.assertEqual(result.stdout, "")
            self.assertIn("20 spheres", result.stderr)
            self.assertEqual(len(json.loads(out.read_text())["spheres"]), 20)

    def test_refined_level_does_not_depend_on_the_thread_count(self):
        # The refinement's distances run on all cores; its sums are in a fixed order, so one
        # and two threads must write the same bytes.
        outputs = []
        for threads in ("1", "2"):
            result = run("approximate", ELEPHANT, "--spheres", "45", "--refine", "4",
                         env={**os.environ, "OMP_NUM_THREADS": threads})
            self.assertEqual(result.returncode, 0, result.stderr)
            outputs.append(result.stdout)
        self.assertEqual(outputs[0], outputs[1])
        plain = run("approximate", ELEPHANT, "--spheres", "45", "--refine", "0")
        self.assertNotEqual(outputs[0], plain.stdout, "--refine moved no sphere")
        default = run("approximate", ELEPHANT, "--spheres", "45")
        self.assertNotEqual(default.stdout, plain.stdout, "the default is not refined")
        # --peak-weight 0 leaves the peak rounds out: another fit, recorded in the parameters.
        squared_only = run("approximate", ELEPHANT, "--spheres", "45", "--peak-weight", "0")
        self.assertEqual(squared_only.returncode, 0, squared_only.stderr)
        self.assertNotEqual(squared_only.stdout, default.stdout)
        self.assertEqual(json.loads(squared_only.stdout)["parameters"]["peak_weight"], 0)
        self.assertEqual(json.loads(default.stdout)["parameters"]["peak_weight"], 1000)

    def test_bad_input_is_one_line_naming_the_file(self):
        for args, fragment in [
            (("approximate", "/no/such.off", "--spheres", "5"), "/no/such.off"),
            (("approximate", ELEPHANT, "--spheres", "0"), ELEPHANT),
            (("approximate", ELEPHANT, "--spheres", "100000"), ELEPHANT),
            (("approximate", ELEPHANT, "--spheres", "ten"), "--spheres"),
            (("approximate", ELEPHANT), "--spheres"),
            (("approximate", ELEPHANT, "--spheres", "5", "--bogus"), "--bogus"),
            (("frobnicate",), "frobnicate"),
        ]:
            with self.subTest(args=args):
                result = run(*args)
                self.assertNotEqual(result.returncode, 0)
                first_line = result.stderr.splitlines()[0]
                self.assertTrue(first_line.startswith("spheremesh: "), result.stderr)
                self.assertIn(fragment, first_line)

    def test_a_bad_mesh_file_is_one_line_naming_its_line(self):
        # A face past the last vertex used to be dropped and the rest approximated (exit 0).
        with tempfile.TemporaryDirectory() as folder:
            path = pathlib.Path(folder) / "bad.off"
            path.write_text("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n")
            result = run("approximate", str(path), "--spheres", "5")
            self.assertNotEqual(result.returncode, 0)
            self.assertEqual(result.stdout, "")
            self.assertEqual(result.stderr.splitlines(),
                             [f"spheremesh: {path}:6: face 0: corner 3 is out of range: the vertices are 0 to 2"])

    def test_evaluate_reads_what_approximate_writes(self):
        with tempfile.TemporaryDirectory() as folder:
            out = pathlib.Path(folder) / "e.json"
            self.assertEqual(run("approximate", ELEPHANT, "--spheres", "45", "-o", str(out)).returncode, 0)
            result = run("evaluate", ELEPHANT, str(out), "--json", "--samples", "20000")
            self.assertEqual(result.returncode, 0, result.stderr)
            self.assertEqual(result.stdout.count("\n"), 1, "one line")
            figures = json.loads(result.stdout)
            self.assertEqual(set(figures), {"hausdorff", "m12", "m21"})
            # 9 significant digits at most: the figures are estimates from samples.
            for value in figures.values():
                self.assertEqual(value, float(f"{value:.9g}"))
            self.assertTrue(0 < figures["m12"] <= figures["hausdorff"] < 20)


# One file per class of hostile input the readers once crashed, hung or exhausted memory on, or
# read silently wrong; each must be refused quickly with this exact message (after the path).
HOSTILE_FILES = [
    ("no_element.ply", "ply\nformat ascii 1.0\nproperty float x\nend_header\n",
     ":3: property before any element"),
    ("header_cut_short.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty fl",
     ":5: expected 'property <type> <name>'"),
    ("counts_missing.off", "OFF\n", ": the file ends before the vertex and face counts"),
    ("claims_2e9_faces.off", "OFF\n4 2000000000 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n",
     ": the file ends after 1 of its 2000000000 faces"),
    ("claims_2e9_corners.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n2000000000 0 1 2\n",
     ":7: face 0 claims 2000000000 corners but its line holds 3 numbers"),
    ("negative_index.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 3\n3 0 2 -1\n",
     ":8: face 1: corner -1 is out of range: the vertices are 0 to 3"),
    ("nan.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 nan\n0 0 1\n3 0 1 2\n", ":5: coordinate 'nan' is not a finite number"),
    ("inf.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 -inf\n0 0 1\n3 0 1 2\n",
     ":5: coordinate '-inf' is not a finite number"),
    ("word.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 zero\n0 0 1\n3 0 1 2\n", ":5: coordinate 'zero' is not a number"),
]


class HostileInputs(unittest.TestCase):
    def test_hostile_files_are_refused_with_their_line(self):
        with tempfile.TemporaryDirectory() as folder:
            for name, text, message in HOSTILE_FILES:
                with self.subTest(file=name):
                    path = pathlib.Path(folder) / name
                    path.write_text(text)
                    result = run("approximate", str(path), "--spheres", "2")
                    self.assertEqual(result.returncode, 1)
                    self.assertEqual(result.stdout, "")
                    self.assertEqual(result.stderr.splitlines(), [f"spheremesh: {path}{message}"])

    def test_every_option_is_bounded_and_refused_outside(self):
        # Each bound keeps a documented value from exhausting memory or time (enrichment 0.9
        # once took 8 GB on bunny00, --resolution 2048 9.3 GB); nothing is clamped silently.
        for args, message in [
            (("--sigma", "-1"), "--sigma must be in [0, 1000], got -1"),
            (("--sigma", "1e9"), "--sigma must be in [0, 1000], got 1000000000"),
            (("--enrich", "0.9"), "--enrich must be in [0, 0.5], got 0.9"),
            (("--point-pull", "1e9"), "--point-pull must be in [0, 1000], got 1000000000"),
            (("--refine", "101"), "--refine must be in [0, 100], got 101"),
            (("--refine", "-1"), "--refine must be in [0, 100], got -1"),
            (("--peak-weight", "-1"), "--peak-weight must be in [0, 1000000], got -1"),
            (("--enrich", "1e-9"), f"{ELEPHANT}: enrichment must be 0 (off) or at least 1e-06"),
            # Within range, but enriching every vertex with most of the others: refused by the
            # pair budget once the mesh is read (2,775 vertices).
            (("--enrich", "0.5", "--refine", "0"),
             f"{ELEPHANT}: enrichment 0.5 adds more than 710400 pairs of vertices (at most 256 per vertex and "
             "16777216 in all), too many to decimate; use a smaller distance (typically 0.01 to 0.03)"),
        ]:
            with self.subTest(args=args):
                result = run("approximate", ELEPHANT, "--spheres", "10", *args)
                self.assertEqual(result.returncode, 1)
                self.assertEqual(result.stderr.splitlines(), [f"spheremesh: {message}"])
        with tempfile.TemporaryDirectory() as folder:
            approximation = str(pathlib.Path(folder) / "e.json")
            self.assertEqual(run("approximate", ELEPHANT, "--spheres", "10", "--refine", "0",
                                 "-o", approximation).returncode, 0)
            for args, message in [
                (("--resolution", "2048"), "--resolution must be in [2, 512], got 2048"),
                (("--resolution", "1"), "--resolution must be in [2, 512], got 1"),
                (("--samples", "0"), "--samples must be in [1, 10000000], got 0"),
                (("--samples", "100000000"), "--samples must be in [1, 10000000], got 100000000"),
            ]:
                with self.subTest(args=args):
                    result = run("evaluate", ELEPHANT, approximation, *args)
                    self.assertEqual(result.returncode, 1)
                    self.assertEqual(result.stderr.splitlines(), [f"spheremesh: {message}"])


if __name__ == "__main__":
    unittest.main(verbosity=2)
