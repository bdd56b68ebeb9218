#!/bin/sh
# Usage: cli_test.sh DPMSR_BINARY EXAMPLES_DIR
#
# Each check runs dpmsr, then tests its exit status and output. Every
# failed check is reported; the script exits 1 if any failed.
dpmsr=$1
examples=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0

fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}

# run ARGS...: runs dpmsr, leaving the status in $status and the output in
# $work/out and $work/err.
run() {
  "$dpmsr" "$@" >"$work/out" 2>"$work/err"
  status=$?
}

# expect_error NAME STATUS TEXT...: the last run exited with STATUS and its
# stderr contains every TEXT (fixed strings).
expect_error() {
  name=$1
  want=$2
  shift 2
  if [ "$status" -ne "$want" ]; then
    fail "$name: exit status $status, expected $want; stderr: $(cat "$work/err")"
  fi
  for text in "$@"; do
    if ! grep -qF -- "$text" "$work/err"; then
      fail "$name: stderr lacks \"$text\"; stderr: $(cat "$work/err")"
    fi
  done
}

# A valid scenario with T = 1/2, whose condition eqn:alpha_T allows
# 9/4 <= alpha <= 15/4; alpha is substituted below.
scenario() {
  cat <<JSON
{"agents": 3, "edges": [[1,2],[2,3],[3,1],[2,1]],
 "T": "1/2", "alpha": "$1", "f": 0,
 "x0": ["0","1","2"], "v0": ["0","0","0"], "steps": 5}
JSON
}

# --- missing file
run simulate "$work/no-such-file.json"
expect_error "missing file" 2 "error: $work/no-such-file.json: cannot read: No such file or directory"

# --- malformed JSON
printf '{"agents": 3,' >"$work/malformed.json"
run simulate "$work/malformed.json"
expect_error "malformed JSON" 2 "error: $work/malformed.json: invalid JSON"

# --- unknown key in a file: named in the message
scenario 3 | sed 's/"f": 0/"f": 0, "stpes": 4/' >"$work/unknown-key.json"
run simulate "$work/unknown-key.json"
expect_error "unknown key" 2 "error: stpes: unknown key"

# --- unknown --example
run simulate --example no-such-example
expect_error "unknown --example" 2 "error: --example: unknown example \"no-such-example\"" \
  "paper-sync-dpmsr"

# --- --decimal 0
run simulate --example paper-sync-dpmsr --decimal 0 --csv -
expect_error "--decimal 0" 2 "error: --decimal: must be in [1, 1000], got 0"
if [ -s "$work/out" ]; then fail "--decimal 0: wrote a CSV anyway"; fi

# --- options CLI11 itself refuses: exit 2, "error: ", the option named
for args in "simulate --example paper-sync-dpmsr --decimal abc:--decimal" \
            "simulate --example paper-sync-dpmsr --engine double:--engine" \
            "simulate --example paper-sync-dpmsr --no-such-option:--no-such-option" \
            "attack x --f 1 --strategy constant --horizon abc:--horizon" \
            "robustness - --r x:--r"; do
  option=${args##*:}
  # shellcheck disable=SC2086
  run ${args%:*} < /dev/null
  if [ "$status" -ne 2 ]; then fail "${args%:*}: exit status $status, expected 2"; fi
  if ! head -c 7 "$work/err" | grep -qF "error: "; then fail "${args%:*}: stderr lacks 'error: '"; fi
  if ! grep -qF -- "$option" "$work/err"; then fail "${args%:*}: stderr lacks $option"; fi
done
run --version
if [ "$status" -ne 0 ]; then fail "--version: exit status $status"; fi
run simulate --help
if [ "$status" -ne 0 ]; then fail "simulate --help: exit status $status"; fi

# --- --steps overrides the scenario and is validated like it
run simulate --example paper-sync-dpmsr --steps -3
expect_error "--steps -3" 2 "error: steps: must be >= 0, got -3"

# --- neither a file nor --example
run simulate
expect_error "no scenario" 2 "error: scenario:"

# --- condition eqn:alpha_T: alpha = 4 gives alpha T = 2 > 15/8
scenario 4 >"$work/alpha.json"
run simulate "$work/alpha.json"
expect_error "alpha_T violated" 2 "error: alpha: condition eqn:alpha_T fails" \
  "--allow-alpha-T-violation"
run simulate "$work/alpha.json" --allow-alpha-T-violation
expect_error "alpha_T violated, overridden" 0
# The boundary alpha = 15/4 (alpha T = 15/8 = 2 - T^2/2) is allowed.
scenario 15/4 >"$work/boundary.json"
run simulate "$work/boundary.json"
expect_error "alpha_T boundary" 0

# --- a validation error from a file read on standard input
scenario 3 | sed 's/"f": 0/"f": -1/' >"$work/f.json"
"$dpmsr" simulate - <"$work/f.json" >"$work/out" 2>"$work/err"
status=$?
expect_error "f < 0 on stdin" 2 "error: f: must be >= 0, got -1"

# --- CSV of the paper's synchronous example: exact fractions by default
run simulate --example paper-sync-dpmsr --csv -
expect_error "paper-sync-dpmsr" 0 "safety interval"
csv=$work/out
if [ "$(head -n 1 "$csv")" != "k,agent,x,v" ]; then
  fail "CSV header is \"$(head -n 1 "$csv")\", expected k,agent,x,v"
fi
rows=$(($(wc -l <"$csv") - 1))
if [ "$rows" -ne 2005 ]; then fail "CSV has $rows data rows, expected 401 * 5 = 2005"; fi
# Row r (0-based, after the header) is k = r / 5, agent r % 5 + 1; four
# fields each.
bad=$(awk -F, 'NR > 1 {
  r = NR - 2
  if (NF != 4 || $1 != int(r / 5) || $2 != r % 5 + 1) { print NR ": " $0; exit }
}' "$csv")
if [ -n "$bad" ]; then fail "CSV row out of order or malformed: $bad"; fi
# k = 0 is the initial state: x0 = (10, 4, 2.5, 1, 8), v0 = (0, -6, -5, 1, 4).
for row in "0,1,10,0" "0,2,4,-6" "0,3,5/2,-5" "0,4,1,1" "0,5,8,4"; do
  if ! grep -qx -- "$row" "$csv"; then fail "CSV lacks the row $row"; fi
done
# Agent 1 is malicious and stays at 10: x_1[k] = 10 and v_1[k] = 0 for every k.
if [ "$(grep -c '^[0-9]*,1,10,0$' "$csv")" -ne 401 ]; then
  fail "agent 1 is not at 10 with v = 0 in all 401 rows"
fi
# Exact values: integers or p/q, no decimal point or exponent.
if grep -v '^k,' "$csv" | grep -q '[.eE]'; then
  fail "CSV values are not exact fractions: $(grep -v '^k,' "$csv" | grep '[.eE]' | head -n 1)"
fi
if ! grep -q '^[0-9]*,[2-5],-\{0,1\}[0-9]*/[0-9]*,' "$csv"; then
  fail "no fractional position of a normal agent in the CSV"
fi

# --- --decimal 8 and --steps
run simulate --example paper-sync-dpmsr --csv - --decimal 8 --steps 3
expect_error "--decimal 8 --steps 3" 0
if [ "$(wc -l <"$work/out")" -ne 21 ]; then
  fail "--steps 3: $(wc -l <"$work/out") lines, expected 1 + 4 * 5 = 21"
fi
for row in "0,1,10.000000,0.0000000" "0,3,2.5000000,-5.0000000" "0,2,4.0000000,-6.0000000" \
           "3,1,10.000000,0.0000000"; do
  if ! grep -qx -- "$row" "$work/out"; then fail "--decimal 8: lacks the row $row"; fi
done

# --- --csv FILE writes the same rows as --csv -
run simulate --example paper-sync-dpmsr --csv "$work/file.csv" --steps 2
expect_error "--csv FILE" 0
"$dpmsr" simulate --example paper-sync-dpmsr --csv - --steps 2 2>/dev/null >"$work/stdout.csv"
if ! cmp -s "$work/file.csv" "$work/stdout.csv"; then fail "--csv FILE differs from --csv -"; fi

# --- the examples directory matches the embedded examples
run simulate "$examples/paper-sync-dpmsr.json" --csv - --steps 5
cp "$work/out" "$work/from-file.csv"
run simulate --example paper-sync-dpmsr --csv - --steps 5
if ! cmp -s "$work/out" "$work/from-file.csv"; then
  fail "examples/paper-sync-dpmsr.json and --example paper-sync-dpmsr differ"
fi

# --- "description" is free text: a string, nothing else
for value in '{"a":1}' '["a"]' '3'; do
  scenario 3 | sed "s/\"f\": 0/\"f\": 0, \"description\": $value/" >"$work/description.json"
  run simulate "$work/description.json"
  expect_error "description $value" 2 "error: description: expected a string, got $value"
done
scenario 3 | sed 's/"f": 0/"f": 0, "description": "free text"/' >"$work/description.json"
run simulate "$work/description.json"
expect_error "description a string" 0

# --- --time-limit: in (0, 10^7] seconds; beyond, infinite or nan refused
printf '1 2\n2 1\n' >"$work/pair.txt"
for value in 1e10 10000000.5 inf nan 0 -1; do
  run robustness "$work/pair.txt" --format edgelist --time-limit "$value"
  expect_error "--time-limit $value" 2 "error: --time-limit: must be in (0, 10000000] seconds, got"
done
# The bound itself is allowed, and decides: the 2-cycle is 1-robust, not 2-robust.
run robustness "$work/pair.txt" --format edgelist --r 1 --time-limit 1e7
expect_error "--time-limit 1e7" 0
if ! grep -qF "(1,1)-robust: yes" "$work/out"; then
  fail "--time-limit 1e7: not decided: $(cat "$work/out")"
fi

# --- verify --summarize: each line's fields checked with FILE:LINE, nothing
# counted twice
line() {  # line INPUT_LINE CLASS RUNS HOLDS SECONDS
  printf '{"graph": "C~", "line": %s, "class": %s, "runs": %s, "holds": %s, "seconds": %s}\n' \
    "$@"
}
for runs in 1e30 -1 2.5 '"3"' 18446744073709551615 null; do
  line 1 '"3-robust"' "$runs" true 0 >"$work/bad.jsonl"
  run verify --summarize "$work/bad.jsonl"
  expect_error "--summarize runs $runs" 2 "error: $work/bad.jsonl:1: runs: expected an integer"
done
{ line 1 '"3-robust"' 1 true 0; line 2 '""' 1 true 0; } >"$work/bad.jsonl"
run verify --summarize "$work/bad.jsonl"
expect_error "--summarize class \"\"" 2 \
  "error: $work/bad.jsonl:2: class: expected a non-empty string, got \"\""
line 1 '"3-robust"' 1 '"yes"' 0 >"$work/bad.jsonl"
run verify --summarize "$work/bad.jsonl"
expect_error "--summarize holds a string" 2 \
  "error: $work/bad.jsonl:1: holds: expected true or false, got \"yes\""
line 1 '"3-robust"' 1 true -0.5 >"$work/bad.jsonl"
run verify --summarize "$work/bad.jsonl"
expect_error "--summarize seconds < 0" 2 \
  "error: $work/bad.jsonl:1: seconds: expected a number >= 0, got -0.5"
{ line 1 '"3-robust"' 3 true 0.5; line 2 '"neither"' 4 false 1; } >"$work/shard0.jsonl"
{ line 3 '"3-robust"' 5 true 1; line 5 '"3-robust"' 1 true 0; } >"$work/shard1.jsonl"
line 3 '"3-robust"' 5 true 1 >"$work/overlap.jsonl"
run verify --summarize "$work/shard0.jsonl" "$work/shard0.jsonl"
expect_error "--summarize the same shard twice" 2 \
  "error: $work/shard0.jsonl:1: graph \"C~\" of input line 1 is already summarized from $work/shard0.jsonl:1"
run verify --summarize "$work/shard0.jsonl" "$work/shard1.jsonl" "$work/overlap.jsonl"
expect_error "--summarize overlapping shards" 2 \
  "error: $work/overlap.jsonl:1: graph \"C~\" of input line 3 is already summarized from $work/shard1.jsonl:1"
# Disjoint shards: 4 graphs, 3 + 4 + 5 + 1 = 13 runs, 1 violation, 2.5 s.
run verify --summarize "$work/shard0.jsonl" "$work/shard1.jsonl"
expect_error "--summarize disjoint shards" 0
if [ "$(cat "$work/out")" != "verified 4 graphs (3-robust: 3, neither: 1), 13 runs, 1 violations, 2.5 s" ]; then
  fail "--summarize disjoint shards: $(cat "$work/out")"
fi

# The split of the runs by arithmetic: the counts or none, summing to runs
# (runs_in_long_double and runs_in_192_bits may be absent, as in older outputs: 0).
split() {  # split IN_DOUBLES_AND_EXACT
  printf '{"graph": "C~", "line": 1, "class": "3-robust", "runs": 3, %s "holds": true, "seconds": 0}\n' "$1"
}
split '"runs_in_doubles": 2, "runs_exact": 2,' >"$work/bad.jsonl"
run verify --summarize "$work/bad.jsonl"
expect_error "--summarize runs_in_doubles + runs_exact != runs" 2 \
  "error: $work/bad.jsonl:1: runs_in_doubles + runs_in_long_double + runs_in_192_bits + runs_exact: expected runs = 3, got 2 + 0 + 0 + 2"
split '"runs_in_doubles": 1, "runs_in_long_double": 1, "runs_exact": 0,' >"$work/bad.jsonl"
run verify --summarize "$work/bad.jsonl"
expect_error "--summarize the three counts != runs" 2 \
  "error: $work/bad.jsonl:1: runs_in_doubles + runs_in_long_double + runs_in_192_bits + runs_exact: expected runs = 3, got 1 + 1 + 0 + 0"
split '"runs_in_doubles": 2,' >"$work/bad.jsonl"
run verify --summarize "$work/bad.jsonl"
expect_error "--summarize runs_exact missing" 2 \
  "error: $work/bad.jsonl:1: runs_exact: missing (required)"
split '"runs_in_doubles": 2, "runs_exact": 1,' >"$work/good.jsonl"
run verify --summarize "$work/good.jsonl"
expect_error "--summarize with the split" 0
if [ "$(cat "$work/out")" != "verified 1 graphs (3-robust: 1), 3 runs (2 decided in doubles, 0 in long double, 0 in 192 bits, 1 exact), 0 violations, 0.0 s" ]; then
  fail "--summarize with the split: $(cat "$work/out")"
fi
split '"runs_in_doubles": 1, "runs_in_long_double": 1, "runs_exact": 1,' >"$work/good.jsonl"
run verify --summarize "$work/good.jsonl"
expect_error "--summarize with the three counts" 0
if [ "$(cat "$work/out")" != "verified 1 graphs (3-robust: 1), 3 runs (1 decided in doubles, 1 in long double, 0 in 192 bits, 1 exact), 0 violations, 0.0 s" ]; then
  fail "--summarize with the three counts: $(cat "$work/out")"
fi

if [ "$failures" -ne 0 ]; then
  echo "$failures check(s) failed"
  exit 1
fi
echo "all CLI checks passed"
