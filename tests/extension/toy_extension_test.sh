#!/usr/bin/env bash
# The toy family and guidance law of toy_extension.cpp through the command line built with
# them (auvsim_toy_cli): a scenario file naming both, --set of their parameters, and a campaign
# varying them by registry key. Run from any folder, with relative paths.
# usage: toy_extension_test.sh AUVSIM_TOY_CLI
set -euo pipefail
cli=$(realpath "$1")
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp "$here/toy.toml" "$here/toy_campaign.toml" "$work/"
mkdir -p "$work/data/vehicles"
cp "$here/../../data/vehicles/sprite200.toml" "$work/data/vehicles/"
sed -i 's|"../../data/vehicles/sprite200.toml"|"data/vehicles/sprite200.toml"|' "$work/toy.toml"
cd "$work"
py=/usr/bin/python3

# 1. The scenario file: the summary names the family, its gains and the law with its
#    parameters; the trace has the law's column; the heading settles at the law's 30 deg.
"$cli" run toy.toml --out run >/dev/null
$py - <<'PY'
import csv, json
s = json.load(open("run/summary.json"))
assert s["heading_controller"] == "toy", s["heading_controller"]
assert s["heading_gains"] == {"k_p": 1.0, "k_d": 2.0}, s["heading_gains"]
assert s["guidance"] == {"law": "toy_hold", "parameters": {"heading_deg": 30.0, "depth_m": 2.0}}, s["guidance"]
rows = list(csv.DictReader(open("run/trace.csv")))
last = rows[-1]
assert abs(float(last["toy_heading_error_deg"])) < 0.5, last["toy_heading_error_deg"]
assert abs(float(last["psi_ref_deg"]) - 30.0) < 1e-9, last["psi_ref_deg"]
PY

# 2. --set reaches both: another gain, another heading to hold, and a bad value refused with
#    the key and the valid range.
"$cli" run toy.toml --set heading.gains.toy.k_p=2.5 --set guidance.toy_hold.heading_deg=-20 \
  --out set >/dev/null
$py - <<'PY'
import csv, json
s = json.load(open("set/summary.json"))
assert s["heading_gains"]["k_p"] == 2.5, s["heading_gains"]
assert s["guidance"]["parameters"]["heading_deg"] == -20.0, s["guidance"]
last = list(csv.DictReader(open("set/trace.csv")))[-1]
assert abs(float(last["psi_deg"]) + 20.0) < 0.5, last["psi_deg"]
PY
if "$cli" run toy.toml --set heading.gains.toy.k_p=-1 --out bad >/dev/null 2>err.txt; then
  echo "a negative toy gain was accepted" >&2
  exit 1
fi
grep -q "heading.gains.toy.k_p" err.txt || { cat err.txt >&2; exit 1; }

# 3. A campaign varying the toy gain and the toy law's heading: every run finishes, and the
#    report's summary has both arms.
"$cli" campaign run toy_campaign.toml --store toy.sqlite --quiet
"$cli" campaign report toy.sqlite --out report
$py - <<'PY'
import json
r = json.load(open("report/report.json"))
text = json.dumps(r)
assert '"toy"' in text and '"bismc"' in text, text[:400]
PY
"$cli" campaign export toy.sqlite --out export.csv
$py - <<'PY'
import csv
rows = list(csv.DictReader(open("export.csv")))
assert len(rows) == 6, len(rows)  # 3 samples x 2 arms
assert all(row["status"] == "ok" for row in rows), rows
toy = {row["heading_IAE"] for row in rows if row["arm"] == "toy"}
assert len(toy) == 3, toy  # a drawn gain and heading per sample
PY
echo "toy extension: file, --set and campaign all passed"
