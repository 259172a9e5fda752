"""Time ``SymmetryGroup.load`` of a committed spec, every check included, by stage (issue 26).

    python benchmarks/bench_spec_load.py [SPEC]     # default robot_specs/solo12.symmetry.yaml

Target: 3 ms for solo12's spec. Prints the best of REPEATS loads, then its stages: libyaml's
parse, the compiled schema check (and, as the ratio the compiled check was written for, jsonschema's
Draft202012Validator on the same document, measured in this run), the consistency checks, the
rest of the document's rebuild, the NPZ's checks and the group law, each with its share.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import yaml  # noqa: E402

from morphoid.io import spec as spec_io  # noqa: E402
from morphoid.io.artifacts import read_artifacts  # noqa: E402
from morphoid.symmetry.group import SymmetryGroup  # noqa: E402

TARGET_MS = 3.0
REPEATS = 50


def best_ms(function, repeats: int = REPEATS) -> float:
    best = float("inf")
    for _ in range(repeats):
        start = time.perf_counter()
        function()
        best = min(best, time.perf_counter() - start)
    return 1e3 * best


def main() -> None:
    import os

    path = Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / "robot_specs" / "solo12.symmetry.yaml"
    text = path.read_text()
    doc = yaml.load(text, Loader=spec_io._YAML_LOADER)
    group = spec_io.from_document(doc, str(path))
    load = best_ms(lambda: SymmetryGroup.load(path))
    stages = {
        "YAML parse (libyaml + PyYAML's constructors)": best_ms(lambda: yaml.load(text, Loader=spec_io._YAML_LOADER)),
        "schema check (compiled)": best_ms(lambda: spec_io.validate(doc, str(path))),
        "consistency checks": best_ms(lambda: spec_io._check_consistency(doc, str(path))),
        "NPZ checks (name, type, size, sha256, arrays)": best_ms(lambda: read_artifacts(path, group)),
        "group law (R and joint maps compose)": best_ms(lambda: spec_io._check_composition(group, str(path))),
    }
    rebuild = best_ms(lambda: spec_io.from_document(doc, str(path)))
    stages["document -> SymmetryGroup (schema and consistency included above)"] = max(
        rebuild - stages["schema check (compiled)"] - stages["consistency checks"], 0.0)
    print(f"load average {os.getloadavg()[0]:.1f}; {path.name} ({len(text) / 1024:.0f} KiB)")
    print(f"SymmetryGroup.load: {load:.2f} ms (best of {REPEATS}), target {TARGET_MS:.0f} ms, "
          f"ratio {load / TARGET_MS:.2f}")
    for name, ms in stages.items():
        print(f"    {name:70s} {ms:6.2f} ms  {ms / load:5.1%}")
    try:
        import jsonschema
    except ImportError:
        return
    interpreted = best_ms(lambda: list(jsonschema.Draft202012Validator(spec_io.schema()).iter_errors(doc)), 20)
    print(f"    jsonschema's Draft202012Validator on the same document: {interpreted:.2f} ms, "
          f"{interpreted / stages['schema check (compiled)']:.0f}x the compiled check")


if __name__ == "__main__":
    main()
