#!/usr/bin/env bash
# The sample-scene yardstick: povc over POV-Ray's 396 sample scenes, each checked, and rendered
# and compared with POV-Ray's own picture when povc reads it. bench/README.md describes it;
# `tools/sample-scenes.sh --help` lists the options. The work is done in sample_scenes.py.
set -euo pipefail
command -v python3 > /dev/null || { echo "sample-scenes: python3 is not installed" >&2; exit 2; }
exec python3 "$(dirname "$0")/sample_scenes.py" "$@"
