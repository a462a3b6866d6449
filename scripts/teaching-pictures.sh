#!/usr/bin/env bash
# Runs every command of docs/teaching.md (the lines of its ```sh blocks, as
# tests/python/test_teaching.py runs them: scripts/teaching_commands.py lists them) in a fresh
# folder, and copies the pictures the lesson shows into docs/images/teaching/: the PNGs the
# commands write, and for each video a frame from its middle (NAME-frame.png, with ffmpeg).
#
#   bash scripts/teaching-pictures.sh [BUILD_DIR]     # BUILD_DIR: build (default), or a path
#
# The lab commands run headless (no display needed). The pictures change only where the
# drawing or the models change: the trainings are deterministic, the lab's live training
# screenshot is not (it depends on how fast the training thread runs).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
build="${1:-build}"
case "$build" in /*) exe="$build/ui/crawlerlab" ;; *) exe="$root/$build/ui/crawlerlab" ;; esac
[ -x "$exe" ] || { echo "teaching-pictures: no $build/ui/crawlerlab: build it first" >&2; exit 1; }
command -v ffmpeg >/dev/null || { echo "teaching-pictures: ffmpeg is needed for the video frames" >&2; exit 1; }

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
ln -s "$root/videos" "$work/videos"
mapfile -t lines < <(python3 scripts/teaching_commands.py)
started=$SECONDS
for line in "${lines[@]}"; do
  echo "+ $line"
  # Each line is shell-quoted by teaching_commands.py; its first word is crawlerlab.
  eval "set -- $line"
  shift
  (cd "$work" && env -u DISPLAY "$exe" "$@" </dev/null)
done
echo "teaching-pictures: ${#lines[@]} commands in $((SECONDS - started)) s"

dest="$root/docs/images/teaching"
mkdir -p "$dest"
# Only what the lesson shows: docs/teaching.md's image links name the files.
for name in $(grep -o '](images/teaching/[^)]*)' docs/teaching.md | sed 's|](images/teaching/||; s|)$||' | sort -u); do
  case "$name" in
    *-frame.png)
      video="$(find "$work/out" -name "${name%-frame.png}.mp4" | head -n 1)"
      [ -n "$video" ] || { echo "teaching-pictures: no video for $name" >&2; exit 1; }
      seconds="$(ffprobe -v error -show_entries format=duration -of csv=p=0 "$video")"
      ffmpeg -loglevel error -y -ss "$(python3 -c "print(float('$seconds') / 2)")" -i "$video" -frames:v 1 "$dest/$name"
      ;;
    *)
      picture="$(find "$work/out" -name "$name" | head -n 1)"
      [ -n "$picture" ] || { echo "teaching-pictures: no command wrote $name" >&2; exit 1; }
      cp "$picture" "$dest/$name"
      ;;
  esac
  echo "docs/images/teaching/$name"
done
