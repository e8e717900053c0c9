#!/usr/bin/env bash
# Runs one benchmark program under callgrind and prints the instructions of each InstrSection:
#   report_callgrind.sh OUT_DIR PROGRAM [ARGS...]
# Instruction counts are repeatable for the same binary and inputs; the millisecond column reads
# them at 100 M instructions per second, the order of a 100 MHz rad-hard Cortex-M7.
set -euo pipefail
out_dir="$1"
shift
program="$1"
name="$(basename "$program")"
mkdir -p "$out_dir"
rm -f "$out_dir/$name".callgrind.*
valgrind --tool=callgrind --collect-atstart=yes --dump-instr=no \
  --callgrind-out-file="$out_dir/$name.callgrind.%p" "$@" >"$out_dir/$name.stdout" 2>"$out_dir/$name.stderr" || {
  echo "benchmark $name failed; see $out_dir/$name.stderr" >&2
  exit 1
}
echo "== $name (host x86-64 instructions, callgrind)"
printf '%-44s %16s %12s\n' "section" "instructions" "ms@100MIPS"
for dump in $(ls "$out_dir/$name".callgrind.* | sort -t. -k4,4n); do
  section=$(sed -n 's/^desc: Trigger: Client Request: //p' "$dump")
  [[ -n "$section" ]] || continue
  ir=$(sed -n 's/^summary: //p; s/^totals: //p' "$dump" | head -1 | awk '{print $1}')
  awk -v s="$section" -v ir="$ir" 'BEGIN { printf "%-44s %16.0f %12.3f\n", s, ir, ir / 1e5 }'
done
cat "$out_dir/$name.stdout"
