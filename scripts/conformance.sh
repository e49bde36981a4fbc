#!/usr/bin/env bash
# The main job: build fixedgl, render every conformance scene on fixedgl and on
# OSMesa (llvmpipe, softpipe as a second opinion), compare, write the report.
exec "$(cd "$(dirname "$0")/.." && pwd)/conformance/run.sh" "$@"
