#!/usr/bin/env bash
# lsgrain-liggghts answers --help with its own text (subcommands and LIGGGHTS's flags) and a
# mistyped subcommand with one line naming it, instead of LIGGGHTS's "Invalid command-line
# argument (./src/lammps.cpp:271)". Neither starts MPI or LIGGGHTS (under timeout: a regression
# that reads stdin as a LIGGGHTS script fails instead of waiting).
# usage: usage.sh LSGRAIN_LIGGGHTS
set -u
bin=$1
pass=0; fail=0
ok()  { pass=$((pass+1)); echo "ok   $1"; }
bad() { fail=$((fail+1)); echo "FAIL $1"; }
out=$(timeout -s KILL 20 "$bin" --help </dev/null 2>&1); rc=$?
if [ $rc -eq 0 ] && echo "$out" | grep -q "lsgrain-liggghts triaxial CONFIG --out DIR" \
   && echo "$out" | grep -q "study triaxial CONFIG" && echo "$out" | grep -q -- "-in FILE" \
   && echo "$out" | grep -q -- "-var NAME VALUE" && ! echo "$out" | grep -q "lammps.cpp"; then ok "--help: subcommands and LIGGGHTS flags"
else bad "--help: rc=$rc $out"; fi
for word in frob help2; do
  err=$(timeout -s KILL 20 "$bin" $word </dev/null 2>&1 >/dev/null); rc=$?
  if [ $rc -eq 1 ] && [ "$(echo "$err" | wc -l)" -eq 1 ] && echo "$err" | grep -q "unknown subcommand '$word'"; then ok "$word: one line naming it"
  else bad "$word: rc=$rc $err"; fi
done
err=$(timeout -s KILL 20 "$bin" --frob </dev/null 2>&1 >/dev/null); rc=$?
if [ $rc -eq 1 ] && echo "$err" | grep -q "unknown option '--frob'"; then ok "--frob: named"; else bad "--frob: rc=$rc $err"; fi
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
