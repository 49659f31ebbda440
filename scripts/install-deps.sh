#!/usr/bin/env bash
# Installs every Debian package finerl needs (apt only; idempotent). Run as root or with sudo available.
set -euo pipefail
PKGS=(
  cmake g++ make pkg-config clang-format
  libtorch-dev libopenblas0-pthread          # OpenBLAS: without it LibTorch falls back to reference BLAS (20x slower)
  libblas-dev                                # CBLAS header and link library (the flat-buffer MLP engine)
  libmujoco-dev libqhull-dev libgl-dev       # qhull + GL: Debian's mujocoConfig.cmake needs them
  libeigen3-dev libcli11-dev nlohmann-json3-dev libfmt-dev libspdlog-dev libyaml-cpp-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libosmesa6-dev libgl1-mesa-dri ffmpeg zlib1g-dev  # headless rendering, H.264 video, PNG
  libcairo2-dev                                     # 2-D pictures of the goal tasks
  libbox2d-dev                                      # Box2D 2.4.1: the Platforms goal task
  python3 python3-numpy python3-matplotlib   # reports (Debian's /usr/bin/python3, no PyPI)
  pybind11-dev python3-dev python3-pytest    # the Python module (python/) and its tests
  python3-torch                              # the export test loads TorchScript policies with torch.jit.load
  clang-16 libclang-rt-16-dev llvm-16        # make fuzz: libFuzzer + sanitizer runtimes, llvm-symbolizer
  slurm-wlm munge                            # the Slurm test (tests/slurm): slurmctld, slurmd, client commands
)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PKGS[@]} packages present"
  exit 0
fi
SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install-deps: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
  SUDO="sudo"
fi
echo "install-deps: installing ${missing[*]}"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
