#!/bin/sh
# xvfb-run on a display number picked from this process's id, so that an Xvfb still shutting
# down on :99 does not collide. /tmp/.X11-unix is made first (on a fresh machine it does not
# exist, and the tests that use this script may start together; they also share one
# RESOURCE_LOCK). -noreset: the server does not reset when its last client leaves.
mkdir -p /tmp/.X11-unix 2>/dev/null && chmod 1777 /tmp/.X11-unix 2>/dev/null
exec xvfb-run -a -n $((100 + $$ % 800)) -s "-screen 0 1280x1024x24 -nolisten tcp -noreset" "$@"
