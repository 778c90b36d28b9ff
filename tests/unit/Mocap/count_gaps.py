#!/usr/bin/env python3
"""Count the gaps (maximal runs of invalid frames, residual < 0) of every marker in a C3D file
with ezc3d (pinned 1.7.2), independently of Parallax: the reference for cli.mocap.info_marker_csv.
Usage: count_gaps.py FILE.c3d"""
import sys

import ezc3d

c = ezc3d.c3d(sys.argv[1])
res = c["data"]["meta_points"]["residuals"][0]  # markers x frames
gaps = invalid = 0
for m in range(res.shape[0]):
    run = 0
    for f in range(res.shape[1]):
        if res[m, f] < 0:
            invalid += 1
            gaps += run == 0
            run += 1
        else:
            run = 0
print(f"gaps={gaps} invalid={invalid}")
