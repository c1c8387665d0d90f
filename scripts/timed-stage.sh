#!/usr/bin/env bash
# timed-stage.sh NAME COMMAND...: runs COMMAND, then says how long it took,
# wall-clock and CPU, so that a CI log shows where its time goes. The exit
# status is COMMAND's.
set -u
name=$1
shift
TIMEFORMAT="==== time: $name: %0R s wall, %0U s user, %0S s system ===="
time "$@"
