#!/bin/sh
# sim_demo view under Xvfb, driven by --keys: its screenshots have clouds in them, and the
# counters key changes the image where the overlay is. Exit 77 (ctest's SKIP_RETURN_CODE) when
# xvfb-run is not installed. The time-of-day keys re-light the frame.
#   view_screenshots.sh SIM_DEMO IMAGE_CHECK OUT_DIR
set -eu
sim_demo=$1
check=$2
out=$3
here=$(dirname "$0")
if ! command -v xvfb-run >/dev/null 2>&1; then
  echo "skipped: xvfb-run is not installed (scripts/install-deps.sh installs xvfb and xauth)"
  exit 77
fi
rm -rf "$out"
mkdir -p "$out"
# A small window and few particles: about a second a run on llvmpipe.
view() {
  name=$1
  shift
  "$here/xvfb_run.sh" "$sim_demo" view fair_weather_flyby --size 320x180 --particles 150 \
    --max-clouds 12 --screenshot "$out/$name.png" "$@" > "$out/$name.log" 2>&1 || {
    echo "sim_demo view ($name) failed:"; cat "$out/$name.log"; exit 1; }
  test -s "$out/$name.png" || { echo "no screenshot $out/$name.png"; cat "$out/$name.log"; exit 1; }
}
# Counters off in both, clouds off (O) in one: what differs is the clouds.
view clouds --keys "c,wait:2"
view no_clouds --keys "c,o,wait:2"
# 6 h later (shift+] twice): re-lit sky, ground and clouds.
view later --keys "c,shift+]:2,wait:1"
grep -q "T19:30:0[0-9]\.[0-9]*Z: sun" "$out/later.log" || { echo "no re-light to 19:30:"; cat "$out/later.log"; exit 1; }
# The scene's clock at 360 s a second: 120 s a frame at the scene's step of 1/3 s; re-lit once
# the sun has moved half a degree (every second frame or so).
view clock --keys "c,wait:3" --time-rate 360
grep -q "^view: 2024-07-14T13:3[0-9]:.*re-lit in" "$out/clock.log" || { echo "the clock did not re-light:"; cat "$out/clock.log"; exit 1; }
# The I key: the cloud pass from auto (impostors, the default) to splats (the reference).
view splats --keys "c,i,wait:2"
grep -q "^view: clouds drawn as splats" "$out/splats.log" || { echo "I did not switch to splats:"; cat "$out/splats.log"; exit 1; }
# The counters overlay on (the default) and off.
view counters --keys "wait:3"
grep -q ", 4 frames" "$out/counters.log" || { echo "unexpected frame count:"; cat "$out/counters.log"; exit 1; }

echo "clouds.png is not blank:"
"$check" not-blank "$out/clouds.png" 8
echo "the clouds change part of the frame (clouds.png against no_clouds.png):"
"$check" differ "$out/clouds.png" "$out/no_clouds.png" 0.03 0.9
# Impostors look like the splats they stand for: at most 5% of the pixels differ by more than 8
# codes (measured 2.1% at this size and frame, most of it the nearest cloud, drawn as splats by
# the pass while its impostor waits for the capture budget).
echo "splats (I) and impostors (the default) look alike (splats.png against clouds.png):"
"$check" differ "$out/splats.png" "$out/clouds.png" 0 0.05
echo "six hours later the sky, the ground and the clouds are lit differently (later.png against clouds.png):"
"$check" differ "$out/later.png" "$out/clouds.png" 0.5 1.0
echo "the counters overlay changes the top of the frame only (counters.png against clouds.png):"
"$check" differ "$out/counters.png" "$out/clouds.png" 0.01 0.5 0.5
