#!/usr/bin/env bash
# Installs the Debian packages rpb needs to build, test and render (Debian 12, as root; the
# GStreamer plugins write the faststart H.264 videos, docs/rendering.md "The files"; the tests
# read the videos back with ffmpeg's ffprobe and open the report in headless Chromium);
# `--fuzz` adds clang's libFuzzer for scripts/fuzz.sh, `--lint` clang-format and clang-tidy for
# scripts/lint.sh.
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config
  libbullet-dev libeigen3-dev libosmesa6-dev
  libopencv-core-dev libopencv-imgproc-dev libopencv-imgcodecs-dev libopencv-videoio-dev
  gstreamer1.0-plugins-base gstreamer1.0-plugins-good gstreamer1.0-plugins-ugly
  libgtest-dev libcli11-dev nlohmann-json3-dev libfmt-dev
  python3-matplotlib python3-scipy python3-numpy
  pybind11-dev python3-dev python3-pytest python3-pandas
  ffmpeg chromium
)
if [ "${1:-}" = "--fuzz" ]; then packages+=(clang-14 libfuzzer-14-dev libclang-rt-14-dev); fi
if [ "${1:-}" = "--lint" ]; then packages+=(clang-format-14 clang-tidy-14); fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
