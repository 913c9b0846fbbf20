#!/usr/bin/env bash
# Makes `import auvsim` work in Debian's /usr/bin/python3 (docs/python.md): installs the Debian
# packages, builds the Release preset's Python module and installs the package into that
# interpreter's site folder under the prefix (default /usr/local, i.e.
# /usr/local/lib/python3.X/dist-packages/auvsim, which Debian's python3 searches).
#   scripts/install-python.sh [PREFIX]
set -euo pipefail
cd "$(dirname "$0")/.."
prefix=${1:-/usr/local}
scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release --target auvsim_python
cmake --install build/release --component python --prefix "$prefix"
if [ "$prefix" = /usr/local ]; then
  (cd / && /usr/bin/python3 -c 'import auvsim; print("auvsim", auvsim.__version__, "from", auvsim.__file__)')
fi
