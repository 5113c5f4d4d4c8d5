"""What the campaign tests share: running scripts/campaign, reading its tables back, and finding
processes left behind."""
import csv
import json
import os
import subprocess

SOURCE = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
CAMPAIGN = os.path.join(SOURCE, "scripts", "campaign")
BIN = os.environ.get("ROVSIM_BIN", os.path.join(SOURCE, "build", "bin"))
PAPER = os.path.join(SOURCE, "config", "paper")
WALL = "wall_s"
ATTEMPTS = "attempts"


def campaign(*args, env=None, timeout=240, **kw):
    """scripts/campaign with `args`; the CompletedProcess (stdout, stderr as text)."""
    env = dict(env or os.environ, ROVSIM_BIN=BIN)
    return subprocess.run([CAMPAIGN] + [str(a) for a in args], env=env, capture_output=True,
                          text=True, timeout=timeout, **kw)


def read_table(path):
    """(header, rows as dicts) of a CSV."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], [dict(zip(rows[0], r)) for r in rows[1:]]


def without_wall(path, machine_columns=(WALL,)):
    """campaign.csv's rows without the wall-time column (or all of `machine_columns`), in order,
    as lists of text."""
    header, rows = read_table(path)
    keep = [c for c in header if c not in machine_columns]
    return [keep] + [[r[c] for c in keep] for r in rows]


def retried(out):
    """What the runs of the campaign in `out` that needed a second attempt said the first time:
    "" when none did."""
    text = ""
    runs = os.path.join(out, "runs")
    for run_id in sorted(os.listdir(runs)):
        log = os.path.join(runs, run_id, "rov_sim.attempt1.log")
        if os.path.exists(log):
            with open(log, errors="replace") as f:
                text += f"--- {run_id}, its first attempt's log ends:\n" + "".join(f.readlines()[-25:])
    return text


def summary(out, run_id):
    with open(os.path.join(out, "runs", run_id, "summary.json")) as f:
        return json.load(f)


def processes_under(path):
    """[(pid, command line)] of the processes whose command line or working folder names `path`
    (what a campaign or its runs would leave running)."""
    found = []
    for pid in os.listdir("/proc"):
        if not pid.isdigit() or int(pid) == os.getpid():
            continue
        try:
            with open(f"/proc/{pid}/cmdline", "rb") as f:
                cmdline = f.read().replace(b"\0", b" ").decode(errors="replace")
            cwd = os.readlink(f"/proc/{pid}/cwd")
        except OSError:
            continue
        if path in cmdline or cwd.startswith(path):
            found.append((int(pid), cmdline.strip()))
    return found
