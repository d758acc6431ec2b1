"""Run one command and measure it: exit status, its log (stdout and stderr), wall seconds and the
peak resident set size and CPU seconds of that process alone (os.wait4's rusage; ru_maxrss in
KiB on Linux: what `/usr/bin/time -v` prints as "Maximum resident set size")."""
import os
import subprocess
import tempfile
import time


def run_measured(cmd):
    """(exit status, log text, wall seconds, peak RSS in MiB, CPU seconds) of `cmd` (a list)."""
    with tempfile.TemporaryFile(mode='w+') as log:
        t0 = time.monotonic()
        p = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT)
        _, status, usage = os.wait4(p.pid, 0)
        wall = time.monotonic() - t0
        p.returncode = os.waitstatus_to_exitcode(status)
        log.seek(0)
        return p.returncode, log.read(), wall, usage.ru_maxrss / 1024.0, usage.ru_utime + usage.ru_stime


def log_line(log, prefix):
    """The first line of `log` that holds `prefix` (after the program's tag), or ''."""
    for line in log.splitlines():
        if prefix in line:
            return line
    return ''
