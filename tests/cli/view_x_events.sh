#!/bin/sh
# sim_demo view driven by real X events under Xvfb (cloudlayer_x_send_input): keys through VTK's
# interactor to the key map (], [ as braceleft, P, L, Esc) and a mouse drag to the camera. Exit
# 77 (ctest's SKIP_RETURN_CODE) when xvfb-run is not installed.
#   view_x_events.sh SIM_DEMO SENDER OUT_DIR
set -eu
sim_demo=$1
sender=$2
out=$3
here=$(dirname "$0")
if ! command -v xvfb-run >/dev/null 2>&1; then
  echo "skipped: xvfb-run is not installed (scripts/install-deps.sh installs xvfb and xauth)"
  exit 77
fi
rm -rf "$out"
mkdir -p "$out"
# The viewer runs until Esc; the sender waits for its window, then types. A drag of 100 pixels
# right and 50 up turns the camera 20 degrees right and 10 up (0.2 degrees a pixel).
"$here/xvfb_run.sh" sh -c "\"$sim_demo\" view fair_weather_flyby --size 320x180 --particles 100 \
  --max-clouds 6 --out \"$out\" > \"$out/view.log\" 2>&1 & pid=\$!; \
  \"$sender\" 'cloudlayer sim_demo view' sleep:1500 key:bracketright key:braceleft drag:100:-50 \
    sleep:500 key:p sleep:500 key:l sleep:300 key:p sleep:500 key:Escape > \"$out/sender.log\" 2>&1; \
  echo \$? > \"$out/sender.rc\"; wait \$pid; echo \$? > \"$out/view.rc\""
cat "$out/view.log" "$out/sender.log"
fail() { echo "FAILED: $1"; exit 1; }
[ "$(cat "$out/sender.rc")" = 0 ] || fail "the sender did not reach the window"
[ "$(cat "$out/view.rc")" = 0 ] || fail "sim_demo view did not exit 0 on Esc"
grep -q "^view: 2024-07-14T14:00:[0-5][0-9]\.[0-9]*Z: sun" "$out/view.log" || fail "] did not step to 14:00"
grep -q "^view: 2024-07-14T13:30:[0-5][0-9]\.[0-9]*Z: sun" "$out/view.log" || fail "[ (braceleft) did not step back"
# The scene's camera heads 38.66 degrees, pitch 2.68 (from -2000,-3000,900 to 2000,2000,1200 in
# config/scenes/fair_weather_flyby.toml): after the drag 58.66 and 12.68.
grep -q "view_0000.png (camera .* hdg 58\.7 pitch 12\.7 roll 0\.0)" "$out/view.log" ||
  fail "the drag did not turn the camera by (20, 10) degrees"
grep -q "view_0001.png (camera .* hdg 58\.7 pitch 0\.0 roll 0\.0)" "$out/view.log" ||
  fail "L did not level the camera"
test -s "$out/view_0001.png" || fail "no screenshot"
echo "ok"
