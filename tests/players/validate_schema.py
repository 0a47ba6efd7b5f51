"""Validates Lottie files against the Lottie specification's JSON schema (as the
lottie-specs package ships it), with jsonschema.

    python validate_schema.py FILE.json|FILE.lottie [...]

Prints each error with its JSON path and exits 1 if any file does not validate. A .lottie
archive's animations are read from it (a/ID.json for each id in its manifest).
"""

import json
import sys
import zipfile
from pathlib import Path

import jsonschema
from lottie_specs.resources import load_specs


def documents(path: Path):
    if path.suffix == ".lottie":
        with zipfile.ZipFile(path) as z:
            manifest = json.loads(z.read("manifest.json"))
            for animation in manifest["animations"]:
                name = f"a/{animation['id']}.json"
                yield f"{path}:{name}", json.loads(z.read(name))
    else:
        yield str(path), json.loads(path.read_text(encoding="utf-8"))


def main() -> int:
    schema = load_specs()
    validator = jsonschema.Draft202012Validator(schema)
    failed = 0
    for arg in sys.argv[1:]:
        for name, doc in documents(Path(arg)):
            errors = sorted(validator.iter_errors(doc), key=lambda e: list(e.absolute_path))
            for e in errors[:20]:
                where = "/".join(str(p) for p in e.absolute_path)
                print(f"{name}: {where}: {e.message[:300]}")
            if errors:
                print(f"{name}: {len(errors)} schema errors")
                failed += 1
            else:
                print(f"{name}: valid")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
