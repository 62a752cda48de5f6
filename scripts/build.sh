#!/usr/bin/env bash
# Installs what rpb needs (Debian packages) and builds it.
#   scripts/build.sh             -> build/        (RelWithDebInfo: optimised, assertions on)
#   scripts/build.sh --sanitize  -> build-asan/   (AddressSanitizer + UndefinedBehaviorSanitizer)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/setup.sh"
dir=build
flags=()
if [ "${1:-}" = "--sanitize" ]; then
  dir=build-asan
  flags=(-DRPB_SANITIZE=ON)
fi
cmake -S "$root" -B "$root/$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "${flags[@]}" >/dev/null
cmake --build "$root/$dir" -j "$(nproc)"
