#!/usr/bin/env bash
# Install sedrock into a temporary prefix and build examples/consumer against it with
# find_package(sedrock), then run it; import the installed Python package from the prefix.
set -euo pipefail
cd "$(dirname "$0")/.."
prefix=$(mktemp -d)
cmake --install build --prefix "$prefix" >/dev/null
cmake -S examples/consumer -B "$prefix/consumer-build" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$prefix/consumer-build" -j"$(nproc)" >/dev/null
"$prefix/consumer-build/consumer"
# The installed Python package, imported from the prefix alone (not the build tree).
pydir=$(sed -n 's/^SEDROCK_PYTHON_INSTALL_DIR:STRING=//p' build/CMakeCache.txt)
if [ -n "$pydir" ]; then
  (cd "$prefix" && PYTHONPATH="$prefix/$pydir" /usr/bin/python3 -c \
    "import sedrock, numpy as np; p = sedrock.Pack(np.arange(2), np.array([[1e-3, 1e-3, 1e-3], [3e-3, 3e-3, 3e-3]]), np.array([5e-4, 5e-4])); sedrock.write_pack('p.csv', p); assert sedrock.read_pack('p.csv').radii[1] == 5e-4; print('python: sedrock', sedrock.__version__, 'from', sedrock.__file__)")
fi
rm -rf "$prefix"
