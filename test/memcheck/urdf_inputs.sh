#!/usr/bin/env bash
# `aerowrench inspect` under valgrind's memcheck on every URDF the project has: the bad-input
# corpus (test/bad_input/urdf/, vehicle/), the published-style test robots (test/sim/data/) and
# the shipped ones (urdf/). The sanitizer builds cannot see inside Debian's uninstrumented
# libraries (TinyXML, urdfdom, assimp); memcheck can: TinyXML's read past the end of a file cut
# off inside a UTF-8 character (test/bad_input/urdf/cut_utf8.urdf) is what it would report.
# Fails on any memcheck error, naming the file. Exit 77 (skipped) without valgrind, unless
# AEROWRENCH_REQUIRE_VALGRIND=1 (.ci/run).
#   test/memcheck/urdf_inputs.sh AEROWRENCH_BINARY SOURCE_DIR
set -uo pipefail
binary=$1 source=$2
if ! command -v valgrind >/dev/null; then
  if [[ ${AEROWRENCH_REQUIRE_VALGRIND:-0} == 1 ]]; then
    echo "FAIL: valgrind not found and AEROWRENCH_REQUIRE_VALGRIND=1 (scripts/install-deps.sh)"
    exit 1
  fi
  echo "skipped: valgrind not found (scripts/install-deps.sh installs it)"
  exit 77
fi
shopt -s nullglob
files=("$source"/test/bad_input/urdf/*.urdf "$source"/test/bad_input/urdf/*.xacro
       "$source"/test/bad_input/vehicle/*.urdf "$source"/test/sim/data/*.urdf "$source"/urdf/*.urdf)
failed=0
for file in "${files[@]}"; do
  # 99: memcheck found an error; aerowrench's own exits are 0 (a model) and 2 (a refused file).
  valgrind -q --error-exitcode=99 "$binary" inspect "$file" >/dev/null 2>"${TMPDIR:-/tmp}/memcheck_urdf.$$"
  status=$?
  if [[ $status -ne 0 && $status -ne 2 ]]; then
    echo "FAIL: $file: exit $status under memcheck:"
    cat "${TMPDIR:-/tmp}/memcheck_urdf.$$"
    failed=1
  fi
done
rm -f "${TMPDIR:-/tmp}/memcheck_urdf.$$"
echo "memcheck: ${#files[@]} URDF files, $([[ $failed == 0 ]] && echo "no errors" || echo "errors above")"
exit $failed
