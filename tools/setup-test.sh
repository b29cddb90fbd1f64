#!/bin/sh
# Installs everything the test suites need, then leaves `npm test` ready to run.
#
#   - Debian packages: Chromium for the browser suite, Xvfb for the GPU suite
#     (headless-gl needs an X server), redis-server for the cluster tests (each test
#     starts its own on a free port), and the build headers headless-gl compiles
#     ANGLE against. As root they are installed with apt; as anyone else the
#     missing ones are listed and the script stops.
#   - npm packages, from the lockfile, including the optional `gl`, which the
#     play command never installs.
#
# Usage: sh tools/setup-test.sh   (the README's test command runs it for you)
set -eu

cd "$(dirname "$0")/.."

# chromium: the browser suite. xvfb, xauth: an X server for headless-gl. fonts-liberation:
# text in screenshots and on the flag. redis-server: the Redis stores and the cluster. The rest
# builds headless-gl (node-gyp compiles ANGLE).
PACKAGES="chromium xvfb xauth fonts-liberation redis-server libxi-dev libglu1-mesa-dev libglew-dev pkg-config python3 make g++"

missing=""
for pkg in $PACKAGES; do
  status=$(dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null || true)
  case "$status" in
    "install ok installed") ;;
    *) missing="$missing $pkg" ;;
  esac
done

if [ -n "$missing" ]; then
  if [ "$(id -u)" -ne 0 ]; then
    echo "setup-test: these Debian packages are missing:$missing" >&2
    echo "setup-test: install them, then run the test command again:" >&2
    echo "  sudo apt-get update && sudo apt-get install -y --no-install-recommends$missing" >&2
    exit 1
  fi
  if ! command -v apt-get >/dev/null 2>&1; then
    echo "setup-test: missing packages:$missing, and apt-get is not available to install them" >&2
    exit 1
  fi
  echo "setup-test: installing$missing"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update
  # shellcheck disable=SC2086 # word splitting of the package list is intended
  apt-get install -y --no-install-recommends $missing
fi

# npm ci wipes node_modules and rebuilds gl (minutes), so only run it when the
# lockfile changed since the last install made by this script.
stamp=node_modules/.flagstick-lock
want=$(sha256sum package-lock.json | cut -d' ' -f1)
have=$(cat "$stamp" 2>/dev/null || true)
if [ "$want" != "$have" ] || [ ! -d node_modules/gl ]; then
  echo "setup-test: npm ci (builds headless-gl from source; takes a few minutes the first time)"
  # node-gyp compiles ANGLE with `make -j$JOBS`: use every core.
  JOBS=max npm ci --include=optional --include=dev
  echo "$want" >"$stamp"
fi

if ! node -e "require('gl')" >/dev/null 2>&1; then
  echo "setup-test: headless-gl did not build; rebuilding it with its log shown" >&2
  JOBS=max npm rebuild gl --foreground-scripts
  node -e "require('gl')" || {
    echo "setup-test: headless-gl still fails to load: the GPU suite cannot run" >&2
    exit 1
  }
fi

echo "setup-test: ready"
