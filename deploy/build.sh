#!/usr/bin/env bash
# Installs missing dependencies (apt-get) and builds Scree in ./build (Release). Idempotent.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/deploy/install-deps.sh"
build_dir="${SCREE_BUILD_DIR:-$root/build}"
# SCREE_WERROR=1 (CI): warnings are errors.
werror=OFF
if [ "${SCREE_WERROR:-0}" = 1 ]; then werror=ON; fi
cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DSCREE_WERROR="$werror" >/dev/null
cmake --build "$build_dir" -j"$(nproc)"
