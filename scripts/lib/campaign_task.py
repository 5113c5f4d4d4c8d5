"""One run of a campaign, and one Slurm array task: the same code runs a run on this machine
(scripts/campaign) and on a cluster's node (the job script calls this file), so that both give
the same record. Python's standard library only: a node needs python3 and nothing else of ours
beyond the campaign's folder, where the job copies this file and rov_sim.

    python3 campaign_task.py --campaign DIR --submission N --task I

A run folder (DIR/runs/ID, written by campaign_plan.py) holds its scenario and run.json:
{"id", "args": rov_sim's arguments but --domain, "timeout_s", "duration_s"}. Running it writes rov_sim.log,
the monitor's summary.json (and csv/ with --keep-records: 12 MB a 30 s run, else --no-csv), and
last result.json: {"id", "exit", "attempts", "wall_s", "domain", "host"}. A run that crashes or hangs past its timeout is tried once more (the first
attempt's log kept as rov_sim.attempt1.log).

Domains. Every run has a DDS domain of its own among base .. base + span - 1, claimed with an
exclusive lock on LOCK_DIR/domain-D.lock (flock: a lock dies with its process, also on kill -9)
for as long as rov_sim runs, so runs that share a machine - two jobs of one campaign, two
campaigns, array tasks on one node - never share a domain. A run prefers base + (its index mod
span) (an array task: its array index), takes the next free one after it, and waits while all
are taken. The lock folder must be on the machine itself (default /tmp/rovsim-domains), not on
a shared file system.
"""
import argparse
import fcntl
import json
import os
import shutil
import socket
import subprocess
import sys
import time

DEFAULT_LOCK_DIR = "/tmp/rovsim-domains"
ATTEMPTS = 2


class DomainPool:
    """Domains base .. base + span - 1, claimed through flock on lock files in lock_dir."""

    def __init__(self, base, span, lock_dir=DEFAULT_LOCK_DIR):
        if span < 1 or base < 0 or base + span - 1 > 232:
            raise ValueError(f"domains {base}..{base + span - 1} are not within DDS's 0..232")
        self.base, self.span, self.lock_dir = base, span, lock_dir

    def claim(self, preferred, on_wait=None):
        """(domain, fd): the first free domain from base + preferred mod span on; waits while
        every one is taken (on_wait(text) is told once)."""
        os.makedirs(self.lock_dir, exist_ok=True)
        try:
            os.chmod(self.lock_dir, 0o1777)  # other users' campaigns lock here too
        except OSError:
            pass
        told = False
        while True:
            for k in range(self.span):
                domain = self.base + (preferred + k) % self.span
                fd = os.open(os.path.join(self.lock_dir, f"domain-{domain}.lock"),
                             os.O_RDONLY | os.O_CREAT, 0o644)
                try:
                    fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
                    return domain, fd
                except BlockingIOError:
                    os.close(fd)
            if on_wait and not told:
                on_wait(f"all of domains {self.base}..{self.base + self.span - 1} are taken on "
                        f"{socket.gethostname()} (locks in {self.lock_dir}): waiting")
                told = True
            time.sleep(0.05)

    @staticmethod
    def release(fd):
        os.close(fd)  # closing the last descriptor drops the flock


def _write_json(path, value):
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        json.dump(value, f, indent=1)
        f.write("\n")
    os.replace(tmp, path)  # a reader sees the whole file or none


def run_one(run_dir, binary, pool, preferred, on_wait=None):
    """Runs the run in run_dir with `binary` (rov_sim) on a domain claimed from `pool`; returns
    (and writes) its result.json."""
    with open(os.path.join(run_dir, "run.json")) as f:
        spec = json.load(f)
    for name in ("result.json", "summary.json"):
        if os.path.exists(os.path.join(run_dir, name)):
            os.remove(os.path.join(run_dir, name))
    log_path = os.path.join(run_dir, "rov_sim.log")
    timeout_s = float(spec["timeout_s"])
    for attempt in range(1, ATTEMPTS + 1):
        domain, lock = pool.claim(preferred + attempt - 1, on_wait)
        try:
            start = time.monotonic()
            with open(log_path, "w") as log:
                try:
                    # The run holds the domain's lock too (pass_fds): a campaign killed with
                    # -9 leaves its rov_sim running, and the domain taken until it ends.
                    code = subprocess.call([binary] + spec["args"] + ["--domain", str(domain)],
                                           cwd=run_dir, stdout=log, stderr=subprocess.STDOUT,
                                           timeout=timeout_s + 30, pass_fds=(lock,))
                except subprocess.TimeoutExpired:
                    code = "hung"
            wall = time.monotonic() - start
        finally:
            pool.release(lock)
        if code == 0 and os.path.exists(os.path.join(run_dir, "summary.json")):
            break
        if attempt < ATTEMPTS:
            with open(log_path, "a") as log:
                log.write(f"[campaign] attempt {attempt}: rov_sim exit {code} "
                          "(negative: killed by that signal)\n")
            os.replace(log_path, os.path.join(run_dir, f"rov_sim.attempt{attempt}.log"))
    result = {"id": spec["id"], "exit": code, "attempts": attempt, "wall_s": wall,
              "domain": domain, "host": socket.gethostname()}
    _write_json(os.path.join(run_dir, "result.json"), result)
    return result


def record_again(run_dir, binary, pool, figures):
    """The run once more with its CSV record (a campaign's runs write only summary.json): in
    lockstep it is the same run, which is checked - its summary must give the same `figures`
    ([(name, path in summary.json)]) - before its record lands in run_dir/csv. Returns
    (csv folder or None, what went wrong)."""
    with open(os.path.join(run_dir, "run.json")) as f:
        spec = json.load(f)
    args = [a for a in spec["args"] if a != "--no-csv"]
    args[args.index("--out") + 1] = "record"
    again = os.path.join(run_dir, "record")
    domain, lock = pool.claim(0)
    try:
        with open(os.path.join(run_dir, "record.log"), "w") as log:
            code = subprocess.call([binary] + args + ["--domain", str(domain)], cwd=run_dir,
                                   stdout=log, stderr=subprocess.STDOUT,
                                   timeout=float(spec["timeout_s"]) + 30)
    finally:
        pool.release(lock)
    if code != 0 or not os.path.exists(os.path.join(again, "summary.json")):
        return None, f"running it again for its record failed (exit {code}, record.log)"

    def pick(path):
        with open(path) as f:
            summary = json.load(f)
        out = []
        for _, keys in figures:
            value = summary
            for k in keys:
                value = value.get(k) if isinstance(value, dict) else None
            out.append(value)
        return out
    first, second = pick(os.path.join(run_dir, "summary.json")), pick(os.path.join(again, "summary.json"))
    if first != second:
        return None, (f"run again for its record, it gave other figures ({second} against "
                      f"{first}): the record in record/ is not this run's")
    os.replace(os.path.join(again, "csv"), os.path.join(run_dir, "csv"))
    shutil.rmtree(again)
    return os.path.join(run_dir, "csv"), ""


def run_task(campaign_dir, submission, task):
    """Array task `task` of submission `submission`: its runs one after another."""
    sub_dir = os.path.join(campaign_dir, "slurm", f"sub{submission}")
    with open(os.path.join(sub_dir, "tasks.json")) as f:
        plan = json.load(f)
    pool = DomainPool(plan["domain_base"], plan["domain_span"], plan["lock_dir"])
    binary = os.path.join(campaign_dir, plan["binary"])
    failed = 0
    for run_id in plan["tasks"][task]:
        result = run_one(os.path.join(campaign_dir, "runs", run_id), binary, pool, task,
                         on_wait=lambda text: print(f"task {task}: {text}", flush=True))
        ok = result["exit"] == 0
        failed += not ok
        print(f"task {task}: run {run_id} on domain {result['domain']} of {result['host']}: "
              f"{'ok' if ok else 'FAILED, exit ' + str(result['exit'])} in {result['wall_s']:.2f} s"
              f"{' (attempt 2)' if result['attempts'] > 1 else ''}", flush=True)
    return 1 if failed else 0


def main():
    parser = argparse.ArgumentParser(description="one Slurm array task of a campaign")
    parser.add_argument("--campaign", required=True, help="the campaign's folder")
    parser.add_argument("--submission", type=int, required=True)
    parser.add_argument("--task", type=int, required=True, help="$SLURM_ARRAY_TASK_ID")
    a = parser.parse_args()
    return run_task(os.path.abspath(a.campaign), a.submission, a.task)


if __name__ == "__main__":
    sys.exit(main())
