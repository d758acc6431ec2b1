#!/usr/bin/python3
"""The peers' tank with a radiating right side: cases/verification/regular_waves.toml copied to
OUT with its [[flume.damping]] table left out and `right = "free-slip"` made "radiating" (the
tank of tests flume_radiating and flume_paddle_reflection).

usage: radiating_tank.py REGULAR_WAVES.toml OUT.toml"""
import sys

lines, out, skip = open(sys.argv[1]).read().split('\n'), [], False
for line in lines:
    if line.startswith('['):
        skip = line.strip() == '[[flume.damping]]'
    if not skip:
        out.append(line.replace('right = "free-slip"', 'right = "radiating"'))
text = '\n'.join(out)
if 'right = "radiating"' not in text:
    sys.exit(f'radiating_tank.py: {sys.argv[1]} has no right = "free-slip" to replace')
open(sys.argv[2], 'w').write(text)
