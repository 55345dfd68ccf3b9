#!/usr/bin/env bash
# Installs the built project into a temporary prefix, builds examples/ against the installed package as an
# outside consumer would (find_package(PumaBlocks) only, no source-tree paths), and runs the example on a
# shipped scenario with the installed data.
#   test_install_package.sh CMAKE SOURCE_DIR BUILD_DIR WORK_DIR
set -euo pipefail
cmake_cmd="$1" src="$2" build="$3" work="$4"
prefix="$work/prefix"
rm -rf "$work"
mkdir -p "$work"

fail() { echo "FAIL: $*" >&2; exit 1; }

"$cmake_cmd" --install "$build" --prefix "$prefix" >"$work/install.log"
data="$prefix/share/puma-blocks"
for f in include/puma_blocks/puma_blocks.h include/puma_blocks/task/task_solver.h \
         share/puma-blocks/puma560/puma560.urdf share/puma-blocks/config/puma560.srdf \
         share/puma-blocks/config/puma560_limits.yaml share/puma-blocks/scenarios/seed-3-scattered.yaml \
         share/puma-blocks/viewer/app.js bin/puma-blocks; do
  [ -e "$prefix/$f" ] || fail "not installed: $f"
done
ls "$prefix"/lib*/cmake/PumaBlocks/PumaBlocksConfig.cmake >/dev/null 2>&1 || \
  ls "$prefix"/lib/*/cmake/PumaBlocks/PumaBlocksConfig.cmake >/dev/null 2>&1 || fail "no PumaBlocksConfig.cmake"
# The public headers must not need FCL or urdfdom.
if grep -rlE '#include *[<"](fcl|urdf_model|urdf_parser|urdfdom)' "$prefix/include/puma_blocks"; then
  fail "installed headers include FCL or urdfdom"
fi

# A real consumer build: only CMAKE_PREFIX_PATH points at the package.
"$cmake_cmd" -S "$src/examples" -B "$work/example-build" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" >"$work/configure.log" || { cat "$work/configure.log" >&2; fail "configure"; }
"$cmake_cmd" --build "$work/example-build" -j2 >"$work/build.log" 2>&1 || { cat "$work/build.log" >&2; fail "build"; }
if grep -q "warning:" "$work/build.log"; then cat "$work/build.log" >&2; fail "the example compiles with warnings"; fi

# Run it with the installed data only: the data directory must be found from the installed library.
status=0
(cd "$work" && env -u PUMA_BLOCKS_DATA_DIR "$work/example-build/plan_and_solve" \
   "$data/scenarios/seed-3-scattered.yaml" 2 "$work/solution") >"$work/run.log" 2>&1 || status=$?
cat "$work/run.log"
[ "$status" -eq 0 ] || fail "plan_and_solve exited $status"
grep -q "data in $data\$\|data in $data)" "$work/run.log" || fail "the example did not use the installed data ($data)"
grep -q '^plan: exact' "$work/run.log" || fail "no exact motion plan"
grep -q '^solve: solved, 3 moves' "$work/run.log" || fail "the task was not solved in 3 moves"
[ -s "$work/solution/solution.json" ] && [ -s "$work/solution/trajectory.csv" ] || fail "no solution files"

# Bad input comes back as the one documented exception, with the CLI's message, exit 2.
status=0
printf 'name: broken\n' >"$work/broken.yaml"
"$work/example-build/plan_and_solve" "$work/broken.yaml" >"$work/bad.log" 2>&1 || status=$?
cat "$work/bad.log"
[ "$status" -eq 2 ] || fail "invalid scenario: exit $status, expected 2"
grep -q "^error: .*broken.yaml" "$work/bad.log" || fail "invalid scenario: no InputError naming the file"

# The installed CLI finds its library and data too.
env -u PUMA_BLOCKS_DATA_DIR "$prefix/bin/puma-blocks" check "$data/scenarios/seed-3-scattered.yaml" 0 90 -90 0 0 0 --deg >"$work/cli.log" 2>&1 \
  || { cat "$work/cli.log" >&2; fail "installed puma-blocks check failed"; }
echo "install test passed: $prefix"
