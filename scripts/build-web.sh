#!/usr/bin/env bash
# Builds the lab for the browser: the ImGui lab compiled to WebAssembly by Debian's emscripten,
# written as a static site to build-web/site/ (index.html, crawlerlab-lab.js, .wasm). Serve it
# with `python3 -m http.server -d build-web/site` or copy the folder to any static host.
# Installs what it needs: emscripten and the header-only libraries (Debian packages), and the
# source packages of Dear ImGui (its core is not in libimgui-dev; the version of the installed
# libimgui-dev) and of zlib, fetched once into build-web/sources with `apt-get source`.
set -euo pipefail
cd "$(dirname "$0")/.."
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive

packages="emscripten dpkg-dev libimgui-dev libstb-dev libeigen3-dev nlohmann-json3-dev libtomlplusplus-dev libcli11-dev cmake"
missing=""
for p in $packages; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
if [ -n "$missing" ]; then
  $SUDO apt-get update -q
  $SUDO apt-get install -y -q --no-install-recommends $packages
fi

# apt-get source needs a deb-src line: the one of the machine's own Debian mirror.
if ! apt-get source --print-uris imgui >/dev/null 2>&1 ||
   [ -z "$(apt-get source --print-uris -qq imgui 2>/dev/null)" ]; then
  # The mirror and suite that libimgui-dev itself comes from, e.g. "500 http://... bookworm/main ...".
  origin="$(apt-cache policy libimgui-dev | awk '/ https?:\/\// {print $2, $3; exit}')"
  mirror="${origin%% *}"
  suite="${origin#* }"
  suite="${suite%%/*}"
  if [ -z "$mirror" ] || [ -z "$suite" ]; then
    mirror="http://deb.debian.org/debian"
    suite="$(. /etc/os-release && echo "$VERSION_CODENAME")"
  fi
  echo "build-web: adding deb-src for $suite from the machine's mirror"
  printf 'Types: deb-src\nURIs: %s\nSuites: %s\nComponents: main\nSigned-By: /usr/share/keyrings/debian-archive-keyring.gpg\n' \
    "$mirror" "$suite" | $SUDO tee /etc/apt/sources.list.d/crawlerlab-src.sources >/dev/null
  $SUDO apt-get update -q
fi

sources=build-web/sources
mkdir -p "$sources"
# Dear ImGui's source at exactly the installed libimgui-dev's version.
imgui_version="$(dpkg-query -W -f='${source:Version}' libimgui-dev)"
imgui_dir="$sources/imgui-$imgui_version"
if [ ! -e "$imgui_dir/imgui.cpp" ]; then
  rm -rf "$sources/imgui-tmp" && mkdir -p "$sources/imgui-tmp"
  (cd "$sources/imgui-tmp" && apt-get source -q "imgui=$imgui_version" >/dev/null)
  found="$(dirname "$(find "$sources/imgui-tmp" -maxdepth 2 -name imgui.cpp | head -1)")"
  rm -rf "$imgui_dir" && mv "$found" "$imgui_dir" && rm -rf "$sources/imgui-tmp"
fi
zlib_dir="$(find "$sources" -maxdepth 1 -type d -name 'zlib-*' | head -1)"
if [ -z "$zlib_dir" ] || [ ! -e "$zlib_dir/crc32.c" ]; then
  rm -rf "$sources/zlib-tmp" && mkdir -p "$sources/zlib-tmp"
  (cd "$sources/zlib-tmp" && apt-get source -q zlib >/dev/null)
  found="$(dirname "$(find "$sources/zlib-tmp" -maxdepth 2 -name crc32.c | head -1)")"
  zlib_dir="$sources/$(basename "$found")"
  rm -rf "$zlib_dir" && mv "$found" "$zlib_dir" && rm -rf "$sources/zlib-tmp"
fi

# emscripten runs its JavaScript tools with node; a Node.js other than Debian's finds Debian's
# JavaScript modules (acorn, ...) only through NODE_PATH.
export NODE_PATH="${NODE_PATH:+$NODE_PATH:}/usr/share/nodejs"
emcmake cmake -S . -B build-web -DCMAKE_BUILD_TYPE=Release \
  -DCRAWLERLAB_IMGUI_SOURCE_DIR="$PWD/$imgui_dir" -DCRAWLERLAB_ZLIB_SOURCE_DIR="$PWD/$zlib_dir" >/dev/null
cmake --build build-web -j"$(nproc)"
echo "build-web: the site is in build-web/site ($(du -sh build-web/site | cut -f1)); serve it with"
echo "  python3 -m http.server -d build-web/site"
