"""The size of an intentional change of the golden numbers, for tests/golden/README.md.

Usage: /usr/bin/python3 moves.py OLD_DIR NEW_DIR
For each metrics JSON in both folders: how many numbers moved, and the largest relative move
|new − old| / |old| overall and per controller family (BC, SMC, BISMC: the path's segment),
with where it happened."""
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from compare import numbers  # noqa: E402


def family(path):
    for part in path.split("."):
        if part.upper() in ("BC", "SMC", "BISMC"):
            return part.upper()
    return "other"


def main():
    old_dir, new_dir = sys.argv[1], sys.argv[2]
    for name in sorted(os.listdir(new_dir)):
        if not name.endswith(".json") or not os.path.exists(os.path.join(old_dir, name)):
            continue
        with open(os.path.join(old_dir, name)) as f:
            old = dict(numbers(json.load(f)))
        with open(os.path.join(new_dir, name)) as f:
            new = dict(numbers(json.load(f)))
        moved = 0
        largest = {}
        for key in sorted(set(old) & set(new)):
            a, b = old[key], new[key]
            if a == b or not isinstance(a, float) or not isinstance(b, float):
                continue
            moved += 1
            relative = abs(b - a) / abs(a) if a != 0 else float("inf")
            fam = family(key)
            if relative > largest.get(fam, (0, ""))[0]:
                largest[fam] = (relative, key, a, b)
        print(f"{name}: {moved} of {len(new)} numbers moved")
        for fam in sorted(largest):
            relative, key, a, b = largest[fam]
            print(f"  {fam}: at most {relative:.2g} relative ({key}: {a!r} -> {b!r})")


if __name__ == "__main__":
    main()
