#!/usr/bin/env bash
# Installs the Debian 12 packages the build, tests and demo need, only those missing.
#   tools/install_deps.sh         what the build and the demo need
#   tools/install_deps.sh --ros   also ROS 1 (rosbag_storage, roscpp, the message headers, rosbag
#                                 info, rosmaster), optional: without it the build reads no .bag
#                                 and has no cfear_ros_node (tools/run_tests.sh
#                                 installs it, tools/run_demo.sh does not)
set -euo pipefail
packages=(
  build-essential cmake pkg-config ccache git clang-format clang time
  libpcl-dev libeigen3-dev libflann-dev libopencv-dev libvtk9-dev zlib1g-dev libdeflate-dev
  libsqlite3-dev
  libgtest-dev libbenchmark-dev libyaml-cpp-dev doxygen
  slurm-wlm munge parallel
  xvfb xauth libx11-dev
  pybind11-dev python3-dev python3-numpy python3-pytest
)
ros_packages=(
  librosbag-storage-dev libroscpp-dev libsensor-msgs-dev libnav-msgs-dev libtf2-msgs-dev
  libstd-msgs-dev python3-rosmaster python3-rosbag
)
case "${1:-}" in
  "") ;;
  --ros) packages+=("${ros_packages[@]}") ;;
  *) echo "install_deps: unknown option '$1' (--ros or nothing)" >&2; exit 2 ;;
esac
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "install_deps: installing ${missing[*]} (libpcl-dev alone takes about 3 minutes)" >&2
sudo=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install_deps: error: not root and no sudo; install: ${missing[*]}" >&2; exit 1; }
  sudo="sudo"
fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
