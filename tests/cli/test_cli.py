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
            (("approximate", ELEPHANT, "--spheres", "5", "--sigma", "-1"), "sigma"),
            (("approximate", ELEPHANT, "--spheres", "5", "--peak-weight", "-1"), "--peak-weight"),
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
            figures = json.loads(result.stdout)
            self.assertEqual(set(figures), {"hausdorff", "m12", "m21"})
            self.assertTrue(0 < figures["m12"] <= figures["hausdorff"] < 20)


if __name__ == "__main__":
    unittest.main(verbosity=2)
