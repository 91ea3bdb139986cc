"""The module and the `shockchain` command give the same results and the same error messages:
contact() bit for bit in every precision, audit() the same verdict and numbers, run() the same summary
and frames, and bad input the command's message."""
import csv
import io
import json
import subprocess

import mpmath
import numpy as np
import pytest

import shockchain
from independent_law import double_law, regime_path

PATH = regime_path(double_law())
COLUMNS = ["h_m", "F_N", "a_m", "h0_m", "a0_m", "stiffness_N_per_m", "energy_J", "work_J", "chi"]


def command(exe, *args, check=True):
    return subprocess.run([exe, *args], capture_output=True, text=True, check=check)


def command_rows(exe, *args):
    return list(csv.DictReader(io.StringIO(command(exe, "contact", *args).stdout)))


def parse(text, precision):
    """A decimal text of the command's CSV in the precision it was printed from (round-trip digits)."""
    if precision == "double":
        return float(text)
    if precision == "long-double":
        return np.longdouble(text)
    with mpmath.workprec(113 if precision == "float128" else 168):
        return mpmath.mpf(text)


@pytest.mark.parametrize("precision", ["double", "long-double", "float128", "mp50"])
@pytest.mark.parametrize("adhesion", [True, False])
def test_contact_is_the_command_bit_for_bit(exe, precision, adhesion):
    rows = command_rows(exe, "--path", ",".join(PATH), "--precision", precision,
                        "--adhesion", "on" if adhesion else "off")
    out = shockchain.contact(PATH, precision=precision, adhesion=adhesion)
    assert len(rows) == len(PATH)
    for i, row in enumerate(rows):
        assert out["regime"][i] == row["regime"]
        for col in COLUMNS:
            # The command prints max_digits10 digits, which read back as the same binary value.
            assert out[col][i] == parse(row[col], precision), (precision, i, col, out[col][i], row[col])


def test_contact_options_are_the_commands_set(exe):
    rows = command_rows(exe, "--path", ",".join(PATH), "--pair", "tool-particle", "--set", "contact.yield_rule=net_force",
                        "--set", "contact.adhesion_radius=plastic", "--set", "contact.c2=1.5")
    out = shockchain.contact(PATH, pair="tool-particle", yield_rule="net_force", adhesion_radius="plastic", c2=1.5)
    assert [float(r["F_N"]) for r in rows] == list(out["F_N"])


@pytest.mark.parametrize("args,call", [
    (["--path", "1e-7", "--pair", "sphere-sphere"], lambda: shockchain.contact([1e-7], pair="sphere-sphere")),
    (["--path", "1e-7", "--precision", "quad"], lambda: shockchain.contact([1e-7], precision="quad")),
    (["--path", "1e-7", "--adhesion", "maybe"], lambda: shockchain.contact([1e-7], adhesion="maybe")),
    (["--path", "1e-7,abc"], lambda: shockchain.contact([1e-7, "abc"])),
    (["--path", "1e-7,nan"], lambda: shockchain.contact([1e-7, float("nan")])),
    (["--path", "1e-7,1e999"], lambda: shockchain.contact(["1e-7", "1e999"])),
    (["--path", "1e-7", "--set", "contact.c2=-1"], lambda: shockchain.contact([1e-7], c2=-1)),
    (["--path", "1e-7", "--set", "contact.yield_rule=sideways"], lambda: shockchain.contact([1e-7], yield_rule="sideways")),
    (["--path", "1e-7", "--set", "particle.poisson_ratio=0.5"], lambda: shockchain.contact([1e-7], **{"particle.poisson_ratio": 0.5})),
    (["--path", "1e-7", "--set", "contact.cc2=1"], lambda: shockchain.contact([1e-7], **{"contact.cc2": 1})),
    (["--path", "1e-7", "--set", "adhesion.work_J_per_m2=50"], lambda: shockchain.contact([1e-7], work_J_per_m2=50)),
])
def test_bad_input_has_the_commands_message(exe, args, call):
    r = command(exe, "contact", *args, check=False)
    assert r.returncode in (1, 2), r
    message = r.stderr.strip().split(": ", 2)[2]  # "shockchain: invalid input: <message>"
    with pytest.raises(ValueError) as e:
        call()
    assert str(e.value) == message


def test_audit_is_the_commands_verdict(exe, tmp_path):
    law = double_law()
    h = [float(x) for x in PATH]
    F = [law.force(x) for x in h]
    F[7] *= 1 + 1e-4  # one sample off by 1e-4: a failure at tolerance 1e-6
    for tol in (1e-6, 1e-3):
        src = tmp_path / "history.csv"
        src.write_text("h_m,F_N\n" + "".join(f"{a!r},{b!r}\n" for a, b in zip(h, F)))
        report = tmp_path / "report.json"
        r = command(exe, "audit", "--input", str(src), "--json", str(report), "--tolerance", str(tol), check=False)
        cli = json.loads(report.read_text())
        py = shockchain.audit(h, F, tolerance=tol)
        assert r.returncode == (0 if cli["verdict"] == "pass" else 5)
        assert py["verdict"] == cli["verdict"] == ("fail" if tol == 1e-6 else "pass")
        for key in ("pair", "adhesion", "precision", "tolerance", "floor", "samples", "first_failure_line",
                    "first_failure_regime"):
            assert py[key] == cli[key], key
        assert py["regimes"].keys() == cli["regimes"].keys()
        for reg, st in cli["regimes"].items():
            for k, v in st.items():
                # The command prints these with 6 significant digits: equal to half a unit in the 6th digit.
                assert py["regimes"][reg][k] == pytest.approx(v, rel=5e-6, abs=0), (reg, k)


def test_run_is_the_commands_run(exe, repo, tmp_path):
    sets = ["chain.count=8", "time.end_s=2e-7", "output.interval_s=2e-8", "hammer.energy_J_per_g=1"]
    out = tmp_path / "out"
    scene = str(repo / "verification/analytic/hertz_pair.toml")
    command(exe, "run", scene, "--quiet", "--out", str(out),
            *[a for s in sets for a in ("--set", s)])
    r = shockchain.run(scene, set=sets)
    cli = json.loads((out / "summary.json").read_text())
    assert list(r.summary) == list(cli)
    for k, v in cli.items():
        if k in ("wall_time_s", "contact_steps_per_s"):  # timings
            continue
        if k == "shockchain_version":  # the module and the command may be built from different commits
            assert r.summary[k].split()[0] == v.split()[0]
            continue
        assert r.summary[k] == v, k
    for name, arr in (("series", r.series), ("particles", r.particles), ("contacts", r.contacts)):
        rows = list(csv.DictReader(open(out / f"{name}.csv")))
        assert len(rows) == len(arr) > 0 and list(rows[0]) == list(arr.dtype.names), name
        for row, rec in zip(rows, arr):
            for col in arr.dtype.names:
                want = row[col] if arr.dtype[col].kind == "U" else type(rec[col].item())(row[col])
                assert rec[col] == want, (name, col)


def test_run_out_writes_the_commands_folder(exe, repo, tmp_path):
    sets = ["chain.count=5", "time.end_s=1e-7", "output.interval_s=2e-8", "hammer.energy_J_per_g=1"]
    scene = str(repo / "verification/analytic/hertz_pair.toml")
    cli, py = tmp_path / "cli", tmp_path / "py"
    command(exe, "run", scene, "--quiet", "--out", str(cli), *[a for s in sets for a in ("--set", s)])
    shockchain.run(scene, set=sets, out=py)
    assert sorted(p.name for p in py.iterdir()) == sorted(p.name for p in cli.iterdir())
    for name in ("series.csv", "particles.csv", "contacts.csv"):
        assert (py / name).read_bytes() == (cli / name).read_bytes(), name
    varying = ("shockchain_version", "wall_time_s", "contact_steps_per_s", "date", "compiler")
    for name in ("summary.json", "manifest.json"):
        a, b = ((d / name).read_text().splitlines() for d in (py, cli))
        assert len(a) == len(b), name
        for x, y in zip(a, b):
            if not any(f'"{k}"' in x for k in varying):
                assert x == y, (name, x, y)
    with pytest.raises(OSError, match=f"output directory '{py}' exists; pass --force to replace it"):
        shockchain.run(scene, set=sets, out=py)
    shockchain.run(scene, set=sets + ["output.contacts=false"], out=py, force=True)
    assert not (py / "contacts.csv").exists()
