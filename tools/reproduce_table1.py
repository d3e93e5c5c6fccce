#!/usr/bin/python3
"""Reproduce the paper's Table 1 on the real meshes of docs/data.md and write docs/results.md.

For every mesh: `spheremesh approximate` at the paper's sphere count (camel 50, elk 45, hand 70,
elephant 45, the others 50), `spheremesh qem` to as many vertices, `spheremesh evaluate` on
both; the table (generated, never typed) puts the paper's figures beside ours.

    tools/reproduce_table1.py [--build build] [--meshes DIR] [--out docs/results.md] [--refine N]
"""
import argparse
import json
import pathlib
import platform
import re
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parent.parent
# (file, spheres, paper model name or None)
MESHES = [
    ("camel.off", 50, "Camel"),
    ("elk.off", 45, "Elk"),
    ("hand.off", 70, "Hand"),
    ("elephant.off", 45, "Elephant"),
    ("refined_elephant.off", 50, None),
    ("bunny00.off", 50, None),
    ("fandisk.off", 50, None),
    ("cow.off", 50, None),
    ("eight.off", 50, None),
    ("elephant-with-holes.off", 50, None),
]
# The paper's Table 1: #V, SM H, M12, M21, QEM H, M12, M21 (percent of the diagonal).
PAPER = {
    "Camel": (2020, 7.201, 0.465, 0.384, 12.477, 1.071, 0.576),
    "Elk": (5194, 2.560, 0.273, 0.289, 20.802, 2.199, 0.936),
    "Hand": (11724, 1.980, 0.324, 0.352, 14.074, 1.140, 0.561),
    "Elephant": (24955, 3.357, 0.564, 0.620, 6.371, 1.038, 0.684),
}


def run(command):
    start = time.perf_counter()
    result = subprocess.run([str(c) for c in command], capture_output=True, text=True)
    seconds = time.perf_counter() - start
    if result.returncode != 0:
        sys.exit(f"failed ({result.returncode}): {' '.join(map(str, command))}\n{result.stderr}")
    return result.stdout, seconds


def off_counts(path):
    """(#vertices, #faces) from an OFF header."""
    words = []
    with open(path) as f:
        for line in f:
            line = line.split("#")[0].strip()
            if line:
                words += line.split()
            if len(words) >= 3 and words[0].upper().endswith("OFF"):
                return int(words[1]), int(words[2])
            if len(words) >= 2 and not words[0].upper().endswith("OFF"):
                return int(words[0]), int(words[1])
    raise ValueError(f"{path}: no OFF header")


# `spheremesh evaluate` without --json also prints the two one-sided maxima, which say on
# which side a Hausdorff distance lies (the --json object is fixed by docs/interfaces.md).
EVALUATE_LINES = re.compile(
    r"hausdorff\s+(?P<hausdorff>[\d.]+) %\s+\(input->approx max (?P<h12>[\d.]+) %, "
    r"approx->input max (?P<h21>[\d.]+) %\)\s+m12\s+(?P<m12>[\d.]+) %.*?\s+m21\s+(?P<m21>[\d.]+) %", re.S)
# ... and, for a sphere-mesh with enclosed voids (filled, not measured), their share and reach.
VOIDS_LINE = re.compile(r"voids\s+(?P<void_share>[\d.]+) %.*?up to (?P<void_max>[\d.]+) %")


def evaluate(tool, mesh, approximation):
    """(figures {hausdorff, h12, h21, m12, m21} in percent of the diagonal, seconds)."""
    output, seconds = run([tool, "evaluate", mesh, approximation])
    match = EVALUATE_LINES.search(output)
    if not match:
        sys.exit(f"unexpected output of spheremesh evaluate {mesh} {approximation}:\n{output}")
    figures = {key: float(value) for key, value in match.groupdict().items()}
    voids = VOIDS_LINE.search(output)
    figures.update({key: float(value) for key, value in voids.groupdict().items()} if voids
                   else {"void_share": 0.0, "void_max": 0.0})
    return figures, seconds


def measure(tool, mesh, spheres, workdir, refine):
    stem = mesh.stem
    sm_path, qem_path = workdir / f"{stem}.json", workdir / f"{stem}_qem.off"
    _, sm_seconds = run([tool, "approximate", mesh, "--spheres", spheres, "--refine", refine, "-o", sm_path])
    sm = json.loads(sm_path.read_text())
    _, qem_seconds = run([tool, "qem", mesh, "--vertices", spheres, "-o", qem_path])
    sm_figures, sm_eval_seconds = evaluate(tool, mesh, sm_path)
    qem_figures, qem_eval_seconds = evaluate(tool, mesh, qem_path)
    qem_vertices, qem_faces = off_counts(qem_path)
    return {
        "input": off_counts(mesh),
        "sm_counts": (len(sm["spheres"]), len(sm["edges"]), len(sm["triangles"])),
        "qem_counts": (qem_vertices, qem_faces),
        "sm": sm_figures, "qem": qem_figures,
        "seconds": (sm_seconds, qem_seconds, sm_eval_seconds, qem_eval_seconds),
    }


METRICS = (("H", "hausdorff"), ("M12", "m12"), ("M21", "m21"))


def paper_misses(row, paper):
    """[(metric, ours, paper's)] where ours is above the paper's figure."""
    if not paper:
        return []
    return [(name, row["sm"][key], paper[1 + k]) for k, (name, key) in enumerate(METRICS)
            if row["sm"][key] > paper[1 + k]]


def qem_misses(row):
    """[(metric, ours, QEM's)] among H and M12 where the sphere-mesh is not below QEM."""
    return [(name, row["sm"][key], row["qem"][key]) for name, key in METRICS[:2]
            if row["sm"][key] >= row["qem"][key]]


def verdict(row, paper):
    notes = []
    if paper:
        misses = paper_misses(row, paper)
        notes.append("≤ paper" if not misses else "above paper: " + ", ".join(m[0] for m in misses))
    beaten = qem_misses(row)
    notes.append("H, M12 < QEM" if not beaten else "not below QEM: " + ", ".join(m[0] for m in beaten))
    return "; ".join(notes)


def void_text(figures):
    """'share % area, up to max': the enclosed voids of the union (not measured in H, M12, M21)."""
    if figures["void_share"] == 0.0:
        return "none"
    return f"{figures['void_share']:.1f}% area, up to {figures['void_max']:.1f}"


def figures_text(misses, whose):
    return ", ".join(f"{name} {ours:.3f} vs {whose} {theirs:.3f} ({ours / theirs:.2f}×)"
                     for name, ours, theirs in misses)


def hausdorff_side(figures):
    """Which one-sided maximum makes the sphere-mesh's Hausdorff distance, and what that means."""
    if figures["h12"] >= figures["h21"]:
        return (f"its Hausdorff distance is input → sphere-mesh ({figures['h12']:.3f}; the other way "
                f"{figures['h21']:.3f}): a part of the input lies that far from the sphere-mesh's surface")
    return (f"its Hausdorff distance is sphere-mesh → input ({figures['h21']:.3f}; the other way "
            f"{figures['h12']:.3f}): a part of the sphere-mesh's surface lies that far from the input")


def miss_note(name, spheres, paper_name, row):
    """A generated sentence on what misses the quality goal for one model, or None."""
    paper = PAPER.get(paper_name)
    by_paper, by_qem = paper_misses(row, paper), qem_misses(row)
    if not by_paper and not by_qem:
        return None
    parts = []
    if by_paper:
        parts.append(f"above the paper's {paper_name} ({paper[0]} vertices; ours {row['input'][0]}): "
                     + figures_text(by_paper, "paper"))
    if by_qem:
        parts.append("not below QEM at the same count: " + figures_text(by_qem, "QEM"))
    if any(m[0] == "H" for m in by_paper + by_qem):
        parts.append(hausdorff_side(row["sm"]))
    if row["qem_counts"][0] != spheres:
        parts.append(f"QEM ended at {row['qem_counts'][0]} vertices, not {spheres}, so the two are not "
                     "at the same count")
    return f"- **{name}** ({spheres} spheres): " + "; ".join(parts) + "."


def write_report(rows, out, tool, refine):
    lines = [
        "# Table 1 reproduced",
        "",
        "Generated by `tools/reproduce_table1.py` (do not edit by hand) on "
        f"{time.strftime('%Y-%m-%d %H:%M')}, {platform.machine()}, with `{tool}`.",
        "",
        "Distances in percent of the input's bounding-box diagonal: H = Hausdorff, M12 = mean input →",
        "approximation, M21 = mean approximation → input; measured by `spheremesh evaluate` (default",
        "sampling: 200000 area samples per surface, maxima also over the input's vertices and refined",
        "around the worst points; sphere-mesh boundary at 128 cells; see docs/measurement.md). The",
        "sphere-mesh's surface is the outer boundary of its union: enclosed voids (the inside of a",
        "hollow shell of slabs, seen from nowhere outside) are filled; \"SM voids\" gives their share of",
        "the union's boundary area and how far their walls get from the input. Sphere-meshes by",
        f"`spheremesh approximate --refine {refine}`: "
        + ("the decimation's spheres, then that many steps of the level's last fit against the input"
           " and two peak rounds of as many on the distances beyond 0.7 of the largest"
           " (docs/design.md)." if refine > 0 else "the decimation's spheres, no last fit."),
        "QEM: OpenMesh's decimater (quadrics + normal-flip veto) to as many vertices as spheres;",
        "where the input's holes stall its collapses above that (elephant-with-holes), `spheremesh",
        "qem` closes them and decimates the closed surface again.",
        "",
        "**Our meshes are not the paper's**: the CGAL data set's camel, elk, hand and elephant have",
        "other resolutions (and possibly other poses or scans) than the paper's (its #V in brackets),",
        "so the paper's figures are a reference to reach, not a like-for-like comparison.",
        "",
        "| model | #V / #F | spheres | SM #S/#E/#T | SM H | SM M12 | SM M21 | SM voids | QEM #V/#F | QEM H | QEM M12 | QEM M21 | verdict |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for name, spheres, paper_name, row in rows:
        sm, qem = row["sm"], row["qem"]
        paper = PAPER.get(paper_name)
        lines.append(
            f"| {name} | {row['input'][0]} / {row['input'][1]} | {spheres} | "
            f"{'/'.join(map(str, row['sm_counts']))} | {sm['hausdorff']:.3f} | {sm['m12']:.3f} | {sm['m21']:.3f} | "
            f"{void_text(sm)} | {row['qem_counts'][0]}/{row['qem_counts'][1]} | {qem['hausdorff']:.3f} | {qem['m12']:.3f} | "
            f"{qem['m21']:.3f} | {verdict(row, paper)} |")
        if paper:
            lines.append(
                f"| *paper: {paper_name} ({paper[0]})* | | {spheres} | | *{paper[1]:.3f}* | *{paper[2]:.3f}* | "
                f"*{paper[3]:.3f}* | | | *{paper[4]:.3f}* | *{paper[5]:.3f}* | *{paper[6]:.3f}* | |")
    notes = [note for note in (miss_note(name, spheres, paper_name, row)
                               for name, spheres, paper_name, row in rows) if note]
    lines += ["", "## What misses the quality goal", "",
              "The goal: H, M12 and M21 at or below the paper's for the models it shows, H and M12 below",
              "QEM's at the same number of primitives for every model. Generated from the table above;",
              "percent of the diagonal."]
    lines += [""] + (notes or ["Nothing: every model meets the goal."])
    if notes:
        lines += ["", "Why, and what would fix it, as far as it has been measured: "
                  "[docs/design.md, Known limits](design.md#known-limits)."]
    lines += [
        "",
        "## Timings (seconds, wall clock, including reading the files)",
        "",
        "`approximate` builds the whole hierarchy, as the paper's timings do (paper: Elephant, 50k",
        "triangles, 1.3 s init + 1.8 s decimation on a 2.5 GHz Core 2 Duo).",
        "",
        "| model | #F | approximate | qem | evaluate SM | evaluate QEM |",
        "|---|---|---|---|---|---|",
    ]
    for name, _, _, row in rows:
        s = row["seconds"]
        lines.append(f"| {name} | {row['input'][1]} | {s[0]:.2f} | {s[1]:.2f} | {s[2]:.2f} | {s[3]:.2f} |")
    out.write_text("\n".join(lines) + "\n")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", default=str(ROOT / "build"))
    parser.add_argument("--meshes", default=str(pathlib.Path.home() / ".cache/spheremesh/meshes"))
    parser.add_argument("--out", default=str(ROOT / "docs/results.md"))
    parser.add_argument("--refine", type=int, default=8,
                        help="spheremesh approximate --refine N (the level's last fit; default 8, "
                             "approximate's own; 0 = the decimation's spheres)")
    args = parser.parse_args()
    tool = pathlib.Path(args.build) / "spheremesh"
    if not tool.is_file():
        sys.exit(f"{tool}: not built (cmake --build {args.build})")
    subprocess.run([sys.executable, str(ROOT / "tools/fetch_meshes.py"), "--dir", args.meshes], check=True)
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for file, spheres, paper_name in MESHES:
            print(f"{file}: {spheres} spheres", flush=True)
            row = measure(tool, pathlib.Path(args.meshes) / file, spheres, pathlib.Path(tmp), args.refine)
            print(f"  SM {row['sm']}  QEM {row['qem']}", flush=True)
            rows.append((file.rsplit(".", 1)[0], spheres, paper_name, row))
    write_report(rows, pathlib.Path(args.out), tool, args.refine)
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
