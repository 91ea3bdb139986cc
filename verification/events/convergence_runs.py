"""Runs of the paper scene for the events studies (imported by convergence.py and horizon_250us.py).

Runner.events(): one `events_run` (JSON summary, and with forces=True the contact forces at every sample time);
Runner.verlet(): one `shockchain run` with the Verlet integrator, its contact forces read back on the same
sample grid (output.interval_s = the grid's spacing, dt = the spacing / 2^j so the frames land on it).
"""
import json
import os
import subprocess
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "analytic"))
import scrun  # noqa: E402


class Runner:
    def __init__(self, shockchain, events_run, tmp, sample):
        self.shockchain, self.events_run, self.tmp, self.sample = shockchain, events_run, tmp, sample

    def events(self, sets, tol, end, precision="double", backend="odeint", sample=None, forces=True, fast=False):
        f = os.path.join(self.tmp, f"f_{len(os.listdir(self.tmp))}.csv")
        cmd = [self.events_run, scrun.PAPER_SCENE, "--precision", precision, "--backend", backend, "--tol", tol,
               "--end", end, "--sample", repr(self.sample) if sample is None else sample]
        for s in sets:
            cmd += ["--set", s]
        if fast:
            cmd += ["--fast"]
        if forces:
            cmd += ["--forces", f]
        p = subprocess.run(cmd, capture_output=True, text=True, check=True)
        d = json.loads(p.stdout)
        d["cmd"] = " ".join(os.path.basename(c) if i == 0 else c for i, c in enumerate(cmd) if c != f)
        if forces:
            a = np.loadtxt(f, delimiter=",", skiprows=1)
            d["t"], d["F"] = a[:, 0], a[:, 1:]
            os.remove(f)
        return d

    def verlet(self, sets, end, dt=None, ft=None, forces=True):
        return scrun.run_on_grid(self.shockchain, dict(x.split("=", 1) for x in sets), end, self.sample, dt=dt,
                                 ft=ft, forces=forces)
