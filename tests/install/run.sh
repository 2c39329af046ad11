#!/usr/bin/env bash
# Installs the build tree into a temporary prefix; builds and runs a downstream project that uses
# find_package(ggk); checks that the installed ggk holds no absolute path of the build machine and
# runs a reproduction from its installed data. Usage: run.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$(cd "$1" && pwd)
source=$(cd "$2" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" >/dev/null
cmake -S "$source/tests/install" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/consumer" >/dev/null
"$work/consumer/consumer"

ggk="$work/prefix/bin/ggk"
for path in "$source" "$build"; do
  if grep -aqF "$path/" "$ggk"; then
    echo "run.sh: the installed ggk contains the path $path" >&2
    exit 1
  fi
done
# From an unrelated folder, with the source tree out of reach of relative paths.
cd "$work"
"$ggk" reproduce fig1-4 --quick --out "$work/results" >"$work/reproduce.log" 2>&1 || {
  cat "$work/reproduce.log" >&2
  exit 1
}
test -s "$work/results/fig1-4-quick/summary.csv"
grep -q "maze:$work/prefix/share/ggk/data/mazes/" "$work/results/fig1-4-quick/config.json"
# The Python package, when the build has it: installed under the prefix, importable from there
# (not from the build tree), and free of the build machine's paths too.
if [ -d "$build/python/ggk" ]; then
  module=$(find "$work/prefix" -name '_ggk*.so' | head -n 1)
  if [ -z "$module" ]; then
    echo "run.sh: the build has the Python package but cmake --install did not install _ggk" >&2
    exit 1
  fi
  for path in "$source" "$build"; do
    if grep -aqF "$path/" "$module"; then
      echo "run.sh: the installed Python module contains the path $path" >&2
      exit 1
    fi
  done
  site=$(dirname "$(dirname "$module")")
  PYTHONPATH="$site" /usr/bin/python3 -c "
import ggk, sys
assert ggk.__file__.startswith('$site'), ggk.__file__
maze = ggk.load_maze('$work/prefix/share/ggk/data/mazes/sutton.txt')
result = ggk.lspi(maze, ggk.sample(maze, 20, 300, 1), kernels=20, sigma=5.0)
assert result.fraction_optimal > 0.5, result
" || { echo "run.sh: the installed Python package does not work" >&2; exit 1; }
fi
echo "install: find_package consumer ran; installed ggk is relocatable and found its data"
