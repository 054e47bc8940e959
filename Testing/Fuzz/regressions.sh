#!/usr/bin/env bash
# SPDX-License-Identifier: AGPL-3.0-or-later
# Runs every input under regressions/ through the command line: each mesh file with `medialabc check FILE`,
# each labelmap (.nii, .nii.gz, .nrrd, .seg.nrrd, .mha) with `medialabc mesh --labelmap FILE --label 1`,
# each folder (a result folder) with `medialabc query --result DIR`. Each must be refused with exit
# status 1 or 2 and exactly one line on stderr -- never a crash, a signal or a hang.
# Usage: regressions.sh BIN_DIR
set -uo pipefail
BIN=${1:?usage: regressions.sh BIN_DIR}
HERE=$(cd "$(dirname "$0")" && pwd)
failed=0
SCRATCH=$(mktemp -d)
trap 'rm -rf "$SCRATCH"' EXIT

# Runs the command in "$@" (at most 120 s) and checks the refusal contract for case $CASE.
expect_refusal() {
  local err status lines
  err=$(timeout 120 "$@" 2>&1 >/dev/null)
  status=$?
  lines=$(printf '%s\n' "$err" | grep -c .)
  if [[ $status -ne 1 && $status -ne 2 ]] || [[ $lines -ne 1 ]]; then
    echo "FAIL $CASE: exit status $status, $lines stderr lines:"
    printf '%s\n' "$err" | head -5
    failed=1
  else
    echo "ok   $CASE: $err"
  fi
}

for input in "$HERE"/regressions/*; do
  CASE=$(basename "$input")
  if [[ -d "$input" ]]; then
    expect_refusal "$BIN/medialabc" query --result "$input" --obstruction 0,0,0
  elif [[ "$input" =~ \.(nii|nii\.gz|nrrd|mha)$ ]]; then
    expect_refusal "$BIN/medialabc" mesh --labelmap "$input" --label 1 --out "$SCRATCH/surface.vtp" --force
  else
    expect_refusal "$BIN/medialabc" check "$input"
  fi
done
exit "$failed"
