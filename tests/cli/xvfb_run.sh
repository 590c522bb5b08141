#!/bin/sh
# xvfb-run on a display number picked from this process's id, so that parallel tests (or an
# Xvfb still shutting down on :99) do not collide.
exec xvfb-run -a -n $((100 + $$ % 800)) -s "-screen 0 1280x1024x24 -nolisten tcp" "$@"
