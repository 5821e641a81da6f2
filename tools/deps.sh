#!/bin/sh
# Installs the Debian packages peel needs that are missing (as root), or
# prints the apt-get line to run (as another user). `make deps` and every
# target that builds run it; run it by hand on a machine without make.
# valgrind, procps (/bin/kill) and assimp-utils (an OBJ reader) are for
# `make test`.
PACKAGES="gcc g++ make pkg-config libc6-dev libconfig-dev libcjson-dev libcriterion-dev libpng-dev
  libopenimageio-dev openimageio-tools povray povray-includes valgrind procps assimp-utils"
# more for one target: `make bench` asks for gmic (its G'MIC comparison),
# `make NAME.mp4` and `NAME.gif` for ffmpeg
PACKAGES="$PACKAGES ${PEEL_EXTRA_PACKAGES:-}"
missing=""
for p in $PACKAGES; do
  dpkg -s "$p" >/dev/null 2>&1 || missing="$missing $p"
done
[ -z "$missing" ] && exit 0
if [ "$(id -u)" = 0 ]; then
  echo "peel: installing$missing"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq && apt-get install -y -qq --no-install-recommends $missing >/dev/null || {
    echo "peel: apt-get could not install$missing"
    exit 1
  }
else
  echo "peel: missing Debian packages; run:"
  echo "  sudo apt-get install -y$missing"
  exit 1
fi
