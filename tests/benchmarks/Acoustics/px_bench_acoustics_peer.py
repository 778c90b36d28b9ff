#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Python peers of px-bench-acoustics (numpy 1.26.4, scipy 1.11.4), same sizes:

- static: 10 s of noise at 48 kHz through a 558-tap filter pair, scipy.signal.oaconvolve on
  the whole signal (offline, the fastest scipy path) -> real-time factor;
- blocks: the same, block by block (128 samples) with numpy uniformly partitioned overlap-save
  (rfft of 256 points, 5 partitions), one source, new filters every block (moving source) ->
  real-time factor and sources in real time;
- ctc: the closed-form regularised 2x2 inversion for 4096 taps (numpy, vectorised over bins).

Prints medians of RUNS runs (CPU time of this process, like the CPU column of Google
Benchmark) as JSON.
"""
import json
import sys
import time

import numpy as np
import scipy
import scipy.signal

FS, BLOCK, TAPS = 48000, 128, 558


def median_time(fn, runs):
    times = []
    for _ in range(runs):
        t0 = time.process_time()
        fn()
        times.append(time.process_time() - t0)
    return float(np.median(times))


def main():
    runs = int(sys.argv[1]) if len(sys.argv) > 1 else 7
    rng = np.random.default_rng(1)
    x = rng.standard_normal(10 * FS).astype(np.float32)
    h = rng.standard_normal((2, TAPS)).astype(np.float32)

    static = median_time(lambda: [scipy.signal.oaconvolve(x, h[e]) for e in range(2)], runs)

    parts = (TAPS + BLOCK - 1) // BLOCK
    hp = np.zeros((2, parts, 2 * BLOCK), np.float32)
    for e in range(2):
        for k in range(parts):
            seg = h[e, k * BLOCK:(k + 1) * BLOCK]
            hp[e, k, :len(seg)] = seg
    nblocks = 2000

    def blocks():
        window = np.zeros(2 * BLOCK, np.float32)
        fdl = np.zeros((parts, BLOCK + 1), np.complex64)
        for b in range(nblocks):
            hs = np.fft.rfft(hp, axis=-1)  # a new filter every block (moving source)
            window[:BLOCK] = window[BLOCK:]
            window[BLOCK:] = x[b * BLOCK:(b + 1) * BLOCK]
            fdl = np.roll(fdl, 1, axis=0)
            fdl[0] = np.fft.rfft(window)
            y = np.fft.irfft((fdl[None] * hs).sum(axis=1), axis=-1)[:, BLOCK:]
        return y

    per_block = median_time(blocks, max(3, runs // 2)) / nblocks

    hh = rng.standard_normal((2, 2, 4096 // 2 + 1)) + 1j * rng.standard_normal((2, 2, 4096 // 2 + 1))
    beta = 1e-3

    def ctc():
        hm = np.moveaxis(hh, -1, 0)  # bins x 2 x 2
        hH = np.conj(np.swapaxes(hm, 1, 2))
        c = np.linalg.solve(hH @ hm + beta * np.eye(2)[None], hH)
        return np.fft.irfft(np.moveaxis(c, 0, -1), n=4096, axis=-1)

    ctc_time = median_time(ctc, runs)
    block_s = BLOCK / FS
    print(json.dumps({
        "numpy": np.__version__, "scipy": scipy.__version__,
        "static_oaconvolve_rt_factor": 10.0 / static,
        "blocks_moving_per_block_us": per_block * 1e6,
        "blocks_moving_rt_factor": block_s / per_block,
        "ctc_design_ms": ctc_time * 1e3,
    }, indent=2))


if __name__ == "__main__":
    main()
