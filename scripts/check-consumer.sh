#!/usr/bin/env bash
# Install sedrock into a temporary prefix and build examples/consumer against it with
# find_package(sedrock), then run it.
set -euo pipefail
cd "$(dirname "$0")/.."
prefix=$(mktemp -d)
cmake --install build --prefix "$prefix" >/dev/null
cmake -S examples/consumer -B "$prefix/consumer-build" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$prefix/consumer-build" -j"$(nproc)" >/dev/null
"$prefix/consumer-build/consumer"
rm -rf "$prefix"
