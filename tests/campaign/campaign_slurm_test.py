#!/usr/bin/env python3
"""scripts/campaign --slurm against a real Slurm (issue 31): a one-node Slurm of the test's own
(local_slurm.py: munged, slurmctld, slurmd under a temporary folder, stopped by pid at the end,
also on failure; if it cannot start, the test fails saying why). A 2 x 2 sweep x 5 seeds runs
here (DDS domains 184-187: --domain-base 184, two jobs) and as a job array of 3 runs a task
(domains 188-189: --domain-base 188 --domain-span 2, task I on 188 + I mod 2), and:
- one task is killed on purpose (scancel) while it runs: it is reported with its log, its runs
  as failed; --resubmit-failed --no-wait reruns only its runs, --collect gathers them;
- the table then equals the local run's value for value, apart from the wall-time and attempts
  columns (a crashed run tried again is the machine's, as its wall time is; its first log is printed);
- nothing is left running: no job, no process of the campaign, no daemon.
To kill a task while it runs, whatever the machine's speed, the test holds both domains' locks
(campaign_task.py) while the job starts: its first tasks wait for a domain, one is cancelled,
then the locks are let go."""
import fcntl
import json
import os
import shutil
import subprocess
import tempfile
import time
import unittest

from campaign_support import (ATTEMPTS, BIN, CAMPAIGN, PAPER, WALL, campaign, processes_under,
                              read_table, retried, without_wall)
from local_slurm import LocalSlurm, alive, in_a_namespace_to_listen_in, parent

SWEEP = ["--seeds", "5", "--duration", "12",
         "--sweep", "controller.yaml:law=asm,smc",
         "--sweep", "disturbance.yaml:model.preset=small,large"]


def read(path):
    """The file's text, "" while it is not there."""
    try:
        with open(path) as f:
            return f.read()
    except FileNotFoundError:
        return ""


def wait_for(what, check, timeout_s=60.0):
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        value = check()
        if value:
            return value
        time.sleep(0.1)
    raise AssertionError(f"{what}: not within {timeout_s:g} s")


class SlurmCampaignTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="rovsim-campaign-slurm-")

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def scontrol_states(self, env, job):
        proc = subprocess.run(["scontrol", "show", "job", "-o", job], env=env,
                              capture_output=True, text=True)
        states = {}
        for line in proc.stdout.splitlines():
            fields = dict(f.split("=", 1) for f in line.split() if "=" in f)
            if fields.get("ArrayTaskId", "").isdigit():
                states[int(fields["ArrayTaskId"])] = fields["JobState"]
        return states

    def test_a_sweep_through_slurm_equals_the_local_one_and_a_killed_task_is_rerun(self):
        local = os.path.join(self.tmp, "local")
        run = campaign(PAPER, *SWEEP, "--out", local, "--jobs", "2", "--domain-base", "184",
                       "--lock-dir", os.path.join(self.tmp, "locks-local"))
        self.assertEqual(run.returncode, 0, run.stdout + run.stderr)
        # A run that crashed once and was run again (its `attempts`) is a machine's event, as its
        # wall time is: the figures are compared, and what the first attempt said is printed.
        machine = (WALL, ATTEMPTS)
        expected = without_wall(os.path.join(local, "campaign.csv"), machine)
        self.assertEqual(len(expected), 21)

        cluster = os.path.join(self.tmp, "cluster")
        locks = os.path.join(self.tmp, "locks-slurm")
        slurm_args = ["--slurm", "--per-task", "3", "--domain-base", "188", "--domain-span", "2",
                      "--lock-dir", locks]
        daemons = []
        with LocalSlurm(os.path.join(self.tmp, "slurm")) as slurm:
            daemons = list(slurm.pids)
            slurmctld = slurm.pid_of("slurmctld")
            env = dict(slurm.env, ROVSIM_BIN=BIN)
            os.makedirs(locks)
            held = []
            for domain in (188, 189):
                fd = os.open(os.path.join(locks, f"domain-{domain}.lock"), os.O_RDONLY | os.O_CREAT)
                fcntl.flock(fd, fcntl.LOCK_EX)
                held.append(fd)
            proc = subprocess.Popen([CAMPAIGN, PAPER, *SWEEP, "--out", cluster, *slurm_args],
                                    env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                    text=True)
            try:
                job_file = os.path.join(cluster, "slurm", "sub0", "job_id")
                job = wait_for("the job submitted", lambda: read(job_file).strip())

                def a_waiting_task():
                    for task, state in sorted(self.scontrol_states(env, job).items()):
                        out = os.path.join(cluster, "slurm", "sub0", f"task-{task}.out")
                        if state == "RUNNING" and "waiting" in read(out):
                            return str(task)
                    return None
                victim = int(wait_for("a task running, waiting for a domain", a_waiting_task))
                subprocess.run(["scancel", f"{job}_{victim}"], env=env, check=True)
                wait_for("the task cancelled",
                         lambda: self.scontrol_states(env, job).get(victim) == "CANCELLED")
            finally:
                for fd in held:
                    os.close(fd)
            stdout, stderr = proc.communicate(timeout=240)

            # The killed task: reported with its state and log, its runs failed; the rest ran.
            self.assertEqual(proc.returncode, 1, stdout + stderr)
            with open(os.path.join(cluster, "slurm", "sub0", "tasks.json")) as f:
                tasks = json.load(f)["tasks"]
            self.assertEqual(len(tasks), 7)  # 20 runs, 3 a task
            for run_id in tasks[victim]:
                self.assertIn(f"run {run_id}: FAILED: did not run to its end (no result.json); "
                              f"array task {job}_{victim} (CANCELLED", stderr)
                self.assertIn(f"log slurm/sub0/task-{victim}.out", stderr)
            self.assertIn(f"scripts/campaign --resubmit-failed {cluster}", stderr)
            header, rows = read_table(os.path.join(cluster, "campaign.csv"))
            failed = sorted(r["point"] + "-" + r["seed"] for r in rows if r["error"])
            self.assertEqual(failed, sorted(r.replace("p", "", 1).replace("-s", "-")
                                            for r in tasks[victim]))
            kept = {r: os.stat(os.path.join(cluster, "runs", r, "result.json")).st_mtime_ns
                    for t in tasks for r in t if t is not tasks[victim]}

            # Only those runs again, without waiting; then collected.
            again = campaign("--resubmit-failed", cluster, "--no-wait", env=env)
            self.assertEqual(again.returncode, 0, again.stdout + again.stderr)
            with open(os.path.join(cluster, "slurm", "sub1", "tasks.json")) as f:
                self.assertEqual(json.load(f)["tasks"], [tasks[victim]])  # 3 a task, as before
            job2 = read(os.path.join(cluster, "slurm", "sub1", "job_id")).strip()
            self.assertIn(job2, again.stdout.splitlines())
            wait_for("the resubmitted job done", lambda: subprocess.run(
                ["squeue", "-h", "-j", job2], env=env, capture_output=True,
                text=True).stdout.strip() == "")
            collected = campaign("--collect", cluster, env=env)
            self.assertEqual(collected.returncode, 0, collected.stdout + collected.stderr)

            # The same table as here, value for value, apart from the wall time.
            print(retried(local) + retried(cluster), flush=True)
            self.assertEqual(without_wall(os.path.join(cluster, "campaign.csv"), machine), expected)
            _, rows = read_table(os.path.join(cluster, "campaign.csv"))
            self.assertEqual(sorted({r[ATTEMPTS] for r in rows} - {"1", "2"}), [])
            for r, mtime in kept.items():
                self.assertEqual(os.stat(os.path.join(cluster, "runs", r, "result.json")).st_mtime_ns,
                                 mtime, f"{r} ran again")
            for t in tasks:
                for r in t:
                    with open(os.path.join(cluster, "runs", r, "result.json")) as f:
                        self.assertIn(json.load(f)["domain"], (188, 189))
            with open(os.path.join(cluster, "slurm", "sub0", f"task-{(victim + 1) % 7}.out")) as f:
                self.assertRegex(f.read(), r"run p\d-s\d on domain 18[89] of ")
            with open(os.path.join(cluster, "report.html")) as f:
                self.assertIn(f"job {job}: 7 array tasks of 20 runs", f.read())

            # Nothing left running but the daemons, which are then stopped.
            self.assertEqual(subprocess.run(["squeue", "-h"], env=env, capture_output=True,
                                            text=True).stdout.strip(), "")
            # slurmctld's own helper (slurmscriptd) belongs to it; a job's slurmstepd would not.
            left = [p for p in processes_under(self.tmp) if p[0] not in daemons and
                    parent(p[0]) != slurmctld]
            self.assertEqual(left, [])
        self.assertEqual([pid for pid in daemons if alive(pid)], [])
        self.assertEqual(processes_under(self.tmp), [])


if __name__ == "__main__":
    in_a_namespace_to_listen_in()  # inside isolate: a namespace of its own with a veth pair
    unittest.main(verbosity=2)
