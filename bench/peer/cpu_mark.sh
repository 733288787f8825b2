#!/bin/sh
# Called by LIGGGHTS's `shell` command (bench/peer/mixer.in): appends the CPU seconds (user +
# system) that the calling LIGGGHTS process (rank 0) has used so far to the file $1.
# system() runs us under `sh -c`, whose parent is LIGGGHTS.
pid=$(ps -o ppid= -p "$PPID" | tr -d ' ')
awk -v hz="$(getconf CLK_TCK)" '{ print ($14 + $15) / hz }' "/proc/$pid/stat" >> "$1"
