#!/usr/bin/env python3
"""Seed inputs for the fuzz harnesses from files of the project (and, when present, the shared
robot models beside it), in each harness's input layout (fuzz/README.md). scripts/fuzz.sh runs it;
nothing it writes is committed.

  make_seeds.py KIND ROOT OUT_DIR [FILE...]

KIND robot | urdf | mesh | report. ROOT is the source folder. Seeds larger than --max-bytes are
skipped. FILE: extra inputs for `report` (solution.json / summary.json written by the CLI).
"""
import argparse
import hashlib
import json
import os
import re
import sys
from pathlib import Path

MESH_EXT = {".stl": 0, ".obj": 1, ".dae": 2}  # fuzz_mesh's selector byte (mesh_fuzzer.cpp)


def external_models(root: Path):
    """The shared models folder beside the project (robots/fetch/robot.yaml names it), if any."""
    d = (root / ".." / "shared" / "models").resolve()
    return [d] if d.is_dir() else []


def write(out: Path, name: str, data: bytes, max_bytes: int) -> bool:
    if len(data) > max_bytes:
        return False
    digest = hashlib.sha1(data).hexdigest()[:10]
    safe = re.sub(r"[^A-Za-z0-9_.-]", "_", name)[:60]
    (out / f"{safe}-{digest}").write_bytes(data)
    return True


def urdf_for_fuzz(text: str) -> str:
    """Every mesh file name -> mesh.stl, the box the robot harnesses write beside the input."""
    return re.sub(r'filename\s*=\s*"[^"]*"', 'filename="mesh.stl"', text)


def robot_seed(yaml_path: Path):
    """robot.yaml + '#@urdf' + URDF + '#@srdf' + SRDF, with the file names fuzz_robot writes."""
    text = yaml_path.read_text()
    urdf = re.search(r"^urdf:\s*(\S+)", text, re.M)
    if not urdf:
        return None
    urdf_path = (yaml_path.parent / urdf.group(1)).resolve()
    if not urdf_path.is_file():
        return None
    srdf = re.search(r"^srdf:\s*(\S+)", text, re.M)
    srdf_text = ""
    if srdf:
        srdf_path = (yaml_path.parent / srdf.group(1)).resolve()
        srdf_text = srdf_path.read_text() if srdf_path.is_file() else ""
    text = re.sub(r"^urdf:.*$", "urdf: robot.urdf", text, flags=re.M)
    text = re.sub(r"^srdf:.*$", "srdf: robot.srdf", text, flags=re.M)
    text = re.sub(r"^package_roots:.*$", "package_roots: [.]", text, flags=re.M)
    return text + "\n#@urdf\n" + urdf_for_fuzz(urdf_path.read_text()) + "\n#@srdf\n" + srdf_text


def robots(root: Path, out: Path, max_bytes: int) -> int:
    n = 0
    for y in sorted(root.glob("robots/*/robot.yaml")) + sorted(root.glob("tests/**/robot.yaml")):
        seed = robot_seed(y)
        if seed is not None:
            n += write(out, y.parent.name, seed.encode(), max_bytes)
    return n


def urdfs(root: Path, out: Path, max_bytes: int) -> int:
    files = sorted(root.glob("robots/**/*.urdf")) + sorted(root.glob("tests/**/*.urdf"))
    for d in external_models(root):
        files += sorted(d.glob("**/*.urdf"))
    n = 0
    for f in files:
        n += write(out, f.name, urdf_for_fuzz(f.read_text(errors="replace")).encode(), max_bytes)
    return n


def meshes(root: Path, out: Path, max_bytes: int) -> int:
    files = []
    for base in [root / "scenarios", root / "robots", root / "tests"] + external_models(root):
        files += [p for p in base.glob("**/*") if p.suffix.lower() in MESH_EXT and p.is_file()]
    n = 0
    for f in sorted(files):
        data = bytes([MESH_EXT[f.suffix.lower()]]) + f.read_bytes()
        n += write(out, f.name, data, max_bytes)
    return n


def compact_solution(doc: dict, origin: Path, root: Path) -> dict:
    """A solution's relative scenario.file made relative to ROOT (fuzz_report's working folder)."""
    sc = doc.get("scenario") if isinstance(doc, dict) else None
    if isinstance(sc, dict) and isinstance(sc.get("file"), str):
        f = Path(sc["file"])
        if not f.is_absolute() and not (root / f).exists() and (origin.parent / f).exists():
            sc["file"] = os.path.relpath((origin.parent / f).resolve(), root)
    return doc


def reports(root: Path, out: Path, max_bytes: int, extra) -> int:
    files = sorted(root.glob("tests/report/fixtures/**/solution.json")) + [Path(e) for e in extra]
    n = 0
    for f in files:
        try:
            doc = compact_solution(json.loads(f.read_text()), f, root)
        except (OSError, ValueError):
            continue
        data = json.dumps(doc, separators=(",", ":")).encode()
        n += write(out, f.parent.name + "_" + f.name, data, max_bytes)
    return n


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("kind", choices=["robot", "urdf", "mesh", "report"])
    ap.add_argument("root", type=Path)
    ap.add_argument("out", type=Path)
    ap.add_argument("files", nargs="*")
    ap.add_argument("--max-bytes", type=int, default=64 * 1024)
    a = ap.parse_args()
    a.out.mkdir(parents=True, exist_ok=True)
    root = a.root.resolve()
    if a.kind == "robot":
        n = robots(root, a.out, a.max_bytes)
    elif a.kind == "urdf":
        n = urdfs(root, a.out, a.max_bytes)
    elif a.kind == "mesh":
        n = meshes(root, a.out, a.max_bytes)
    else:
        n = reports(root, a.out, a.max_bytes, a.files)
    print(f"make_seeds.py {a.kind}: {n} seeds in {a.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
