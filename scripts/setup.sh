#!/usr/bin/env bash
# Installs the Debian 12 packages Marionette needs (only those missing) and builds it.
# Idempotent; runs as root without prompts (or through sudo). Usage: scripts/setup.sh [build-dir]
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR="${1:-build}"

PACKAGES=(
  g++ cmake make pkg-config
  libeigen3-dev                         # core: linear algebra
  libmujoco-dev libqhull-dev            # simulation (qhull: needed by MuJoCo's CMake target)
  libegl-dev libegl1-mesa libgl1-mesa-dri libopengl-dev   # headless EGL rendering
  libglfw3-dev                          # viewer window (used only when a display exists)
  xvfb xauth                            # virtual display for the viewer test
  libtinyxml2-dev                       # URDF reading, behavior-tree XML
  cppzmq-dev libzmq3-dev                # Groot2 live monitoring of behavior trees (ZeroMQ)
  clang libclang-rt-14-dev              # libFuzzer target of the behavior-tree parsers
  libyaml-cpp-dev                       # configuration files
  nlohmann-json3-dev                    # JSON output
  libstb-dev                            # PNG writing
  libopencv-dev                         # laser-spot perception: image I/O, HSV baseline
  libopencv-contrib-dev                 # ArUco marker pose (bimanual grasp)
  libtorch-dev libopenblas0-pthread     # SpotNet laser-spot detector (libtorch, fast BLAS)
  liborocos-kdl-dev libkdl-parser-dev liburdfdom-dev   # KDL cross-checks and baseline
  libompl-dev libfcl-dev liboctomap-dev libccd-dev      # assistive arm: planning, collisions, occupancy
  libgtest-dev libgmock-dev             # tests
  python3-numpy python3-pil             # scripts/composite_spots.py (spots drawn by other models) and its test
  gnuplot-nox                           # plots in mission reports
  ffmpeg                                # mission videos
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# System tools first: a pyenv/conda python3 earlier in PATH can confuse Debian's CMake configs.
export PATH="/usr/bin:/bin:$PATH"
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release ${MARIONETTE_CMAKE_ARGS:-}
cmake --build "$BUILD_DIR" -j"${MARIONETTE_JOBS:-2}"
