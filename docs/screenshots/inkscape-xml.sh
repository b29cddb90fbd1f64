#!/bin/bash
# The XML-editor screenshots of docs/levels.md (levels-xml-*.png), taken with Debian's Inkscape
# 1.2 under Xvfb: each opens an e2e fixture with one shape selected, opens Edit > XML Editor
# and grabs the screen. Needs `apt-get install inkscape xdotool imagemagick xvfb`; not part of
# the project's set-up. Run from the repository root:
#   xvfb-run -a -s "-screen 0 1280x800x24" docs/screenshots/inkscape-xml.sh
set -euo pipefail
export HOME="${TMPDIR:-/tmp}/flagstick-inkscape-home"
mkdir -p "$HOME"
shot() { # fixture, id, output
  inkscape --with-gui --actions="select-by-id:$2" "tests/fixtures/client/$1" >/dev/null 2>&1 &
  local pid=$!
  sleep 22
  local win
  win=$(xdotool search --onlyvisible --name "${1%.svg}" | head -1)
  xdotool windowsize "$win" 1280 800
  sleep 1
  xdotool mousemove 59 12 click 1 # Edit
  sleep 2
  xdotool mousemove 108 620 click 1 # XML Editor...
  sleep 5
  import -window root -crop 1060x640+0+0 "docs/screenshots/$3"
  kill "$pid"
}
shot e2e-slope.svg hill levels-xml-slope.png
shot e2e-bumper.svg bumper levels-xml-bumper.png
shot e2e-teleport.svg portal levels-xml-teleport.png
