#!/bin/sh
# The exact engine against an independent model written with Python's
# fractions (bench/python_fractions_model.py): the paper's synchronous
# example must give identical exact fractions after 60 steps.
# Usage: python_cross_check.sh DPMSR_BINARY SOURCE_DIR
set -eu
steps=60
expected=$(python3 "$2/bench/python_fractions_model.py" $steps --print-final | tail -n +2)
actual=$("$1" simulate --example paper-sync-dpmsr --steps $steps --csv - 2>/dev/null |
         grep "^$steps," | cut -d, -f2-)
if [ "$expected" != "$actual" ]; then
  echo "exact engine and Python fractions model differ at k = $steps"
  echo "python:"; echo "$expected"; echo "engine:"; echo "$actual"
  exit 1
fi
echo "identical exact state at k = $steps for all 5 agents"
