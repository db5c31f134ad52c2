#!/usr/bin/env bash
# bench/peers.sh -- `make bench-peers`: Mitsuba 3's mitsuba.warp (LLVM variant, one thread)
# side by side with mcwarp, in a venv of its own (.venv-peers, requirements-peers.txt).
# Skips with a clear message (exit 0) where the peer cannot be installed or run.
set -u
cd "$(dirname "$0")/.."
PY=${PYTHON:-python3}
VENV=.venv-peers
skip() { echo "bench-peers: skipped: $*"; exit 0; }

# The LLVM backend of Dr.Jit loads libLLVM at run time; Debian 12 ships it as libllvm19.
llvm_path() { ldconfig -p 2>/dev/null | awk '/libLLVM(-[0-9]+)?\.so/ {print $NF}' | sort -V | tail -n 1; }
if [ -z "$(llvm_path)" ]; then
  if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null; then
    echo "bench-peers: installing libllvm19 (Dr.Jit's LLVM backend)"
    if ! apt-cache policy libllvm19 2>/dev/null | grep -q 'Candidate: [0-9]'; then apt-get update -qq || true; fi
    apt-get install -y -qq libllvm19 >/dev/null || skip "apt-get install libllvm19 failed"
  else
    skip "no libLLVM on this machine (Debian 12: apt-get install libllvm19, as root)"
  fi
fi
LLVM=$(llvm_path)
[ -n "$LLVM" ] || skip "libLLVM still not found after installing libllvm19"
export DRJIT_LIBLLVM_PATH="$LLVM"

if [ ! -f "$VENV/.deps" ] || [ requirements-peers.txt -nt "$VENV/.deps" ]; then
  echo "bench-peers: creating $VENV (pip install -r requirements-peers.txt; mitsuba is a large wheel)"
  "$PY" -m venv "$VENV" || skip "could not create $VENV"
  "$VENV/bin/python" -m pip install -q -r requirements-peers.txt || skip "pip could not install requirements-peers.txt"
  touch "$VENV/.deps"
fi
"$VENV/bin/python" -c "import mitsuba, drjit" 2>/dev/null || skip "mitsuba does not import in $VENV"

# mcwarp from the source tree (its extension was built by make all) and the C driver
PYTHONPATH=python "$VENV/bin/python" -m mcwarp._bench_peers "$@" || { echo "bench-peers: the peer run failed"; exit 1; }
