"""Compares two metrics JSON files number by number, exactly (the regression test's core).

Usage: /usr/bin/python3 compare.py GOLDEN.json ACTUAL.json
Only numbers are compared (strings such as file paths depend on where the repository lives).
Exits 1 listing every number that differs, 0 when all are bit-identical."""
import json
import sys


def numbers(node, path=""):
    if isinstance(node, dict):
        for key in sorted(node):
            yield from numbers(node[key], f"{path}.{key}" if path else key)
    elif isinstance(node, list):
        for i, item in enumerate(node):
            yield from numbers(item, f"{path}[{i}]")
    elif isinstance(node, bool) or node is None:
        yield path, node
    elif isinstance(node, (int, float)):
        yield path, float(node)


def main():
    golden_path, actual_path = sys.argv[1], sys.argv[2]
    with open(golden_path) as f:
        golden = dict(numbers(json.load(f)))
    with open(actual_path) as f:
        actual = dict(numbers(json.load(f)))
    problems = []
    for key in sorted(set(golden) | set(actual)):
        if key not in actual:
            problems.append(f"  {key}: missing (golden {golden[key]!r})")
        elif key not in golden:
            problems.append(f"  {key}: not in golden (actual {actual[key]!r})")
        elif golden[key] != actual[key]:
            problems.append(f"  {key}: golden {golden[key]!r}, actual {actual[key]!r}")
    if problems:
        print(f"{actual_path} differs from {golden_path} in {len(problems)} numbers:")
        print("\n".join(problems[:40]))
        return 1
    print(f"{actual_path}: {len(golden)} numbers bit-identical to {golden_path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
