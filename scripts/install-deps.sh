#!/usr/bin/env bash
# Installs, with apt-get, the Debian packages mnemo needs; does nothing when all are present. Runs as
# root on a fresh Debian 12 machine (sudo is used when not root and available).
#   install-deps.sh run    what building `mnemo` and its page and running the main job need (make run)
#   install-deps.sh test   that, and what the tests, the benchmarks and CI need (make test, the default)
set -euo pipefail
mode="${1:-test}"

packages=(
  build-essential cmake pkg-config
  libbdd-dev           # BuDDy: the BDD package of the GR(1) engine
  libcli11-dev         # command line
  nlohmann-json3-dev   # JSON controllers, regions, traces
  libfmt-dev           # formatting
  libboost-dev         # Boost.Geometry (maps), Beast (the studio's HTTP and WebSocket)
)
if [ "$mode" = test ]; then
  packages+=(
    libgtest-dev libgmock-dev  # GoogleTest / CTest
    libbenchmark-dev     # Google Benchmark (bench/)
    time                 # /usr/bin/time for peak memory in bench/
    ccache               # compiler cache: .ci/run builds twice (Release and sanitizers)
    chromium             # the browser the studio's page is tested in (tests/studio-web/)
    python3              # examples/robots/point_robot.py, the jsonl robot of tests/robot/
    # ROS 1 (Debian's own packages): the ros1 transport links roscpp when they are there, and
    # tests/robot/ runs it against a real rosmaster and a rospy move_base robot. `make run` leaves
    # them out: mnemo builds and runs without ROS.
    libroscpp-dev libactionlib-dev libtopic-tools-dev libmove-base-msgs-dev libstd-srvs-dev librosbag-dev
    python3-rospy python3-rosmaster python3-rostopic python3-actionlib python3-move-base-msgs
    python3-geometry-msgs python3-std-msgs python3-rosbag python3-roslaunch
  )
elif [ "$mode" != run ]; then
  echo "install-deps: unknown mode '$mode' (run or test)" >&2; exit 2
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

# Node and npm build the studio's page (web/); checked as commands, since a machine may have them
# from another source than Debian's packages (whose npm would then conflict).
command -v node >/dev/null 2>&1 || missing+=(nodejs)
command -v npm >/dev/null 2>&1 || missing+=(npm)

if [ ${#missing[@]} -gt 0 ]; then
  echo "install-deps: installing ${missing[*]}"
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then
    if command -v sudo >/dev/null 2>&1; then SUDO="sudo"; else
      echo "install-deps: need root (or sudo) to install: ${missing[*]}" >&2; exit 1
    fi
  fi
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# The page's npm packages, exactly as web/package-lock.json pins them (npm writes
# node_modules/.package-lock.json on each install, so a newer lock file means a stale install).
web="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/web"
# Vite 8 and playwright-core need Node.js 20.19 or newer (this machine kind has 20; Debian 12's own is
# 18): with an older one the page is not built and its browser tests are left out, the rest builds.
if ! node -e 'const [a, b] = process.versions.node.split(".").map(Number); process.exit(a > 20 || (a === 20 && b >= 19) ? 0 : 1)'; then
  echo "install-deps: Node.js $(node --version) is older than 20.19: the studio's page will not be built" >&2
elif [ ! -f "$web/node_modules/.package-lock.json" ] || [ "$web/package-lock.json" -nt "$web/node_modules/.package-lock.json" ]; then
  echo "install-deps: npm ci in web/"
  (cd "$web" && npm ci --no-audit --no-fund --loglevel=error)
fi
