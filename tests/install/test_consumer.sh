#!/usr/bin/env bash
# Installs the built library into a temporary prefix, builds the consumer project against it and runs it.
# Usage: test_consumer.sh BUILD_DIR SOURCE_DIR MPIRUN
set -euo pipefail
build=$(cd "$1" && pwd) source=$(cd "$2" && pwd) mpirun=$3
work=$(mktemp -d -t fracas-consumer.XXXXXX)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
cmake -S "$source/tests/install/consumer" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" \
      -DCMAKE_BUILD_TYPE=Release > "$work/configure.log"
cmake --build "$work/build" -j2 > "$work/build.log"
cd "$work"
"$mpirun" --allow-run-as-root --oversubscribe -np 1 "$work/build/consumer" "$source/tests/install/consumer/scene.xml"
