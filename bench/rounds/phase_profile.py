#!/usr/bin/env python3
"""Run `repose run` under perf in a pty; log (CLOCK_MONOTONIC, simulated t) from its progress line."""
import os, pty, re, sys, time, subprocess
out, tag = sys.argv[1], sys.argv[2]
args = sys.argv[3:]
cmd = ["perf", "record", "-k", "CLOCK_MONOTONIC", "-e", "cpu-clock", "-F", "400", "-o", f"{out}/{tag}.perf.data", "--"] + args
log = open(f"{out}/{tag}.times", "w")
pid, fd = pty.fork()
if pid == 0:
    os.execvp(cmd[0], cmd)
buf = b""
pat = re.compile(rb"t = ([0-9.e+-]+) / ")
while True:
    try:
        data = os.read(fd, 4096)
    except OSError:
        break
    if not data:
        break
    now = time.clock_gettime(time.CLOCK_MONOTONIC)
    buf += data
    parts = buf.split(b"\r")
    buf = parts[-1]
    for p in parts[:-1]:
        m = pat.search(p)
        if m: log.write(f"{now:.6f} {m.group(1).decode()}\n")
        elif p.strip(): log.write("# " + p.decode(errors="replace").strip().replace("\n", " | ") + "\n")
    log.flush()
log.write("# " + buf.decode(errors="replace").replace("\n", " | ") + "\n")
os.waitpid(pid, 0)
