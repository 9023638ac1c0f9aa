#!/usr/bin/env bash
# Installs the built Fracas into a temporary prefix, then checks what a user of the installation gets:
#  - every header lies under <prefix>/include/fracas (nothing under generic roots such as include/driver/), one
#    installed per header of the sources;
#  - <prefix>/bin/fracas runs without LD_LIBRARY_PATH: --version, and a small scene to its end;
#  - an external CMake project (consumer/) finds the package, compiles every installed header on its own and
#    runs a host application that adds its own module.
# Usage: test_consumer.sh BUILD_DIR SOURCE_DIR MPIRUN
set -euo pipefail
build=$(cd "$1" && pwd) source=$(cd "$2" && pwd) mpirun=$3
work=$(mktemp -d -t fracas-consumer.XXXXXX)
trap 'rm -rf "$work"' EXIT
fail() { echo "install test: $*" >&2; exit 1; }
prefix="$work/prefix"
cmake --install "$build" --prefix "$prefix" > "$work/install.log"

roots=$(ls "$prefix/include")
[ "$roots" = fracas ] || fail "$prefix/include holds $(echo $roots) instead of fracas/ alone"
expected=$(( $(find "$source/src/fracas" "$source/packages" -name '*.hpp' | wc -l) + 1 ))  # + Version.hpp
installed=$(find "$prefix/include/fracas" -name '*.hpp' | wc -l)
[ "$installed" -eq "$expected" ] || fail "$installed headers installed, the sources have $expected"

unset LD_LIBRARY_PATH
version=$("$prefix/bin/fracas" --version) || fail "the installed fracas --version failed"
echo "installed: $version"
mkdir "$work/plain"
cp "$source/tests/install/plain_scene.xml" "$work/plain/"
(cd "$work/plain" && "$mpirun" --allow-run-as-root --oversubscribe -np 1 "$prefix/bin/fracas" plain_scene.xml) ||
  fail "the installed fracas could not run plain_scene.xml"
[ -f "$work/plain/results/installed/summary.json" ] || fail "the installed fracas wrote no summary.json"

cmake -S "$source/tests/install/consumer" -B "$work/build" -DCMAKE_PREFIX_PATH="$prefix" \
      -DCMAKE_BUILD_TYPE=Release > "$work/configure.log" || { cat "$work/configure.log"; exit 1; }
cmake --build "$work/build" -j2 > "$work/build.log" 2>&1 || { tail -n 60 "$work/build.log"; exit 1; }
echo "compiled $installed installed headers, each on its own"
cd "$work"
"$mpirun" --allow-run-as-root --oversubscribe -np 2 "$work/build/consumer" "$source/tests/install/consumer/scene.xml"
