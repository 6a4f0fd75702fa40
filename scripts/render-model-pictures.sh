#!/usr/bin/env bash
# Regenerates models/pictures/*.png (home pose of every model) with build/tools/render_model.
# Planar robots moving on a horizontal plane are drawn from above.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --build build --target render_model >/dev/null
for f in models/*.xml; do
  name=$(basename "$f" .xml)
  case "$name" in
    rp_planar|planar2r|planar3r) view=--top ;;
    *) view= ;;
  esac
  build/tools/render_model "$f" "models/pictures/$name.png" --width 640 --height 480 $view
  echo "models/pictures/$name.png"
done
